/** Copies a link whose hash holds the compressed graph; the link is also shown to copy by hand. */
import { useState } from 'react';
import { useEditor } from './context';
import { encodeShare } from './share';

export function ShareButton() {
  const { store } = useEditor();
  const [link, setLink] = useState<{ url: string; copied: boolean } | null>(null);
  const share = async () => {
    const url = `${location.origin}${location.pathname}${encodeShare(store.serialize())}`;
    let copied = false;
    try {
      await navigator.clipboard.writeText(url);
      copied = true;
    } catch {
      /* no clipboard permission: the field below holds the link */
    }
    setLink({ url, copied });
  };
  return (
    <div className="share">
      <button type="button" className="ed-btn" onClick={share} title="Copy a link that opens this graph">Share</button>
      {link && (
        <div className="share-pop" role="dialog" aria-label="Share link">
          <span>{link.copied ? 'Link copied.' : 'Copy this link:'} {link.url.length} characters</span>
          <input readOnly aria-label="Share link" value={link.url} onFocus={(e) => e.currentTarget.select()} />
          <button type="button" className="mini-btn" aria-label="Close" onClick={() => setLink(null)}>×</button>
        </div>
      )}
    </div>
  );
}

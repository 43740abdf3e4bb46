/** Copies a link whose hash holds the compressed graph, and the sampler archive when it is
 *  small enough; the link is also shown to copy by hand, with what became of the archive. */
import { useState } from 'react';
import { useEditor } from '../document/context';
import { encodeShareLink, type ArchiveInLink } from '../document/share';

/** The archive the sliders use, if the core says it fits the graph as it is now (it may have been edited since). */
function archiveToShare(env: ReturnType<typeof useEditor>, json: string): { text: string | null; note: ArchiveInLink | null } {
  const text = env.archives.currentFor(env.client.getSnapshot().graphName);
  if (!text) return { text: null, note: null };
  const problem = env.core.checkArchive(json, text);
  return problem ? { text: null, note: { kind: 'omitted', reason: `archive not in the link: it does not fit the graph as it is now (${problem})` } } : { text, note: null };
}

function archiveLine(a: ArchiveInLink): string {
  if (a.kind === 'included') return 'The sampler archive is in the link.';
  if (a.kind === 'omitted') return `The link holds the graph only: ${a.reason}.`;
  return '';
}

export function ShareButton() {
  const env = useEditor();
  const [link, setLink] = useState<{ url: string; copied: boolean; archive: string } | null>(null);
  const share = async () => {
    const json = env.store.serialize();
    const offered = archiveToShare(env, json);
    const { hash, archive } = encodeShareLink(json, offered.text);
    const url = `${location.origin}${location.pathname}${hash}`;
    let copied = false;
    try {
      await navigator.clipboard.writeText(url);
      copied = true;
    } catch {
      /* no clipboard permission: the field below holds the link */
    }
    setLink({ url, copied, archive: archiveLine(offered.note ?? archive) });
  };
  return (
    <div className="share">
      <button type="button" className="ed-btn" onClick={share} title="Copy a link that opens this graph (and its sampler archive when small enough)">Share</button>
      {link && (
        <div className="share-pop" role="dialog" aria-label="Share link">
          <span>{link.copied ? 'Link copied.' : 'Copy this link:'} {link.url.length} characters</span>
          <input readOnly aria-label="Share link" value={link.url} onFocus={(e) => e.currentTarget.select()} />
          <button type="button" className="mini-btn" aria-label="Close" onClick={() => setLink(null)}>×</button>
          {link.archive && <span className="share-archive" role="status" aria-label="Archive in the link">{link.archive}</span>}
        </div>
      )}
    </div>
  );
}

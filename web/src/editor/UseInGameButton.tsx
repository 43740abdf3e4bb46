/** "Use in your game": the install line, a snippet with the current document embedded, and
 *  downloads of the snippet (a self-contained module) and of the document. */
import { useState } from 'react';
import { useEditor } from '../document/context';
import { download } from '../files/download';
import { INSTALL_LINE, gameSnippet, snippetStem } from './gameSnippet';

export function UseInGameButton() {
  const env = useEditor();
  const [doc, setDoc] = useState<string | null>(null);
  const snippet = doc === null ? '' : gameSnippet(doc);
  return (
    <div className="share">
      <button type="button" className="ed-btn" onClick={() => setDoc(doc === null ? env.store.serialize() : null)}
        title="Put this controller, live, into your own three.js or web game (the runtime package)">Use in your game</button>
      {doc !== null && (
        <div className="share-pop game-pop" role="dialog" aria-label="Use in your game">
          <span>Install the runtime package (the same core as this editor, as WebAssembly):</span>
          <input readOnly aria-label="Install command" value={INSTALL_LINE} onFocus={(e) => e.currentTarget.select()} />
          <button type="button" className="mini-btn" aria-label="Close" onClick={() => setDoc(null)}>×</button>
          <span>This graph in a three.js scene (the document is embedded as it is now):</span>
          <textarea readOnly aria-label="Code snippet" value={snippet} rows={10} onFocus={(e) => e.currentTarget.select()} />
          <div className="game-downloads">
            <button type="button" className="mini-btn" onClick={() => download(`${snippetStem(doc)}.game.js`, snippet, 'text/javascript')}>Download snippet</button>
            <button type="button" className="mini-btn" onClick={() => download(`${snippetStem(doc)}.json`, doc)}>Download document</button>
          </div>
        </div>
      )}
    </div>
  );
}

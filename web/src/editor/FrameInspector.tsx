/** The selected frame's title, colour and state: rename, recolour, collapse, delete (its
 *  nodes stay). Every change is one undo step (typing a title: one per pause). */
import { useId } from 'react';
import { useEditor } from '../document/context';
import { editorOf, FRAME_COLORS } from '../document/editorData';
import { useDoc } from '../document/hooks';
import { TextField } from '../ui/fields';

export function FrameInspector({ id }: { id: string }) {
  const { store } = useEditor();
  const doc = useDoc(store);
  const labelId = useId();
  const frames = editorOf(doc).frames;
  const i = frames.findIndex((f) => f.id === id);
  if (i < 0) return <aside className="inspector" aria-label="Inspector" />;
  const f = frames[i];
  const color = f.color ?? FRAME_COLORS[i % FRAME_COLORS.length];
  return (
    <aside className="inspector" aria-label="Inspector">
      <header className="inspector-head">
        <span className="inspector-type">frame</span>
        <code className="inspector-id">{f.id}</code>
      </header>
      <p className="inspector-doc">
        {f.nodes.length} node{f.nodes.length === 1 ? '' : 's'}
        {f.notes?.length ? ` and ${f.notes.length} note${f.notes.length === 1 ? '' : 's'}` : ''}. Drag its title to move them;
        drop a node in or out of it to change what it holds (Alt+P takes the selection out). Editor-only: the graph runs the same.
      </p>
      <div className="param-row">
        <label htmlFor={labelId}>title</label>
        <TextField id={labelId} label="frame title" value={f.label} placeholder={f.id} onChange={(v) => store.updateFrame(f.id, { label: v })} />
      </div>
      <div className="param-row">
        <label>colour</label>
        <div className="frame-swatches" role="radiogroup" aria-label="frame colour">
          {FRAME_COLORS.map((c) => (
            <button key={c} type="button" role="radio" aria-checked={c === color} aria-label={`colour ${c}`} className={`swatch${c === color ? ' on' : ''}`}
              style={{ background: c }} onClick={() => store.updateFrame(f.id, { color: c })} />
          ))}
          <input type="color" aria-label="custom frame colour" value={color} onChange={(e) => store.updateFrame(f.id, { color: e.target.value })} />
        </div>
      </div>
      <div className="param-row">
        <label>state</label>
        <div className="frame-actions">
          <button type="button" className="mini-btn" onClick={() => store.updateFrame(f.id, { collapsed: !f.collapsed })}>
            {f.collapsed ? 'Expand' : 'Collapse'} (H)
          </button>
          <button type="button" className="mini-btn" onClick={() => store.remove([], [], { frames: [f.id] })}>Delete frame (nodes stay)</button>
        </div>
      </div>
    </aside>
  );
}

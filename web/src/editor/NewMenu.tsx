/** New: a blank document or a starter template. Opened like a gallery example, so the
 *  graph that was open stays one Undo away. */
import { usePopover } from '../ui/usePopover';
import { useEditor } from '../document/context';
import { openExample } from '../files/openActions';
import { STARTERS } from './starters';

export function NewMenu() {
  const env = useEditor();
  const { open, setOpen, box } = usePopover();
  return (
    <div className="gallery" ref={box}>
      <button type="button" className="ed-btn" aria-expanded={open} aria-haspopup="menu" onClick={() => setOpen(!open)}>New</button>
      {open && (
        <div className="gallery-pop" role="menu" aria-label="New graph" onKeyDown={(e) => e.key === 'Escape' && setOpen(false)}>
          {STARTERS.map((s, i) => (
            <button key={s.name} type="button" role="menuitem" className="gallery-item" autoFocus={i === 0} data-starter={s.name} onClick={() => {
              setOpen(false);
              openExample(env, { name: s.name, json: s.json });
              env.session.notify({ kind: 'info', text: `New graph from "${s.title}". Undo (Ctrl+Z) brings back the graph that was open.` });
            }}>
              <span className="gallery-title">{s.title}</span>
              <span className="gallery-text">{s.text}</span>
            </button>
          ))}
        </div>
      )}
    </div>
  );
}

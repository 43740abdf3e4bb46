/** The example gallery: every graph in graphs/, with its description; opening one starts
 *  it fresh in the simulation, running. */
import { usePopover } from '../ui/usePopover';
import { useEditor } from '../document/context';
import { GRAPHS, type GraphFile } from '../graphs';
import { openExample } from './openActions';

function summary(g: GraphFile): { title: string; text: string; nodes: number } {
  try {
    const v = JSON.parse(g.json) as { name?: unknown; description?: unknown; nodes?: unknown[] };
    return { title: typeof v.name === 'string' && v.name ? v.name : g.name, text: typeof v.description === 'string' ? v.description : '', nodes: v.nodes?.length ?? 0 };
  } catch {
    return { title: g.name, text: 'this file is not valid JSON', nodes: 0 };
  }
}

export function Gallery() {
  const env = useEditor();
  const { open, setOpen, box } = usePopover();
  return (
    <div className="gallery" ref={box}>
      <button type="button" className="ed-btn" aria-expanded={open} onClick={() => setOpen(!open)}>Examples</button>
      {open && (
        <div className="gallery-pop" role="dialog" aria-label="Examples" onKeyDown={(e) => e.key === 'Escape' && setOpen(false)}>
          {GRAPHS.length === 0 && <p className="muted">No example graphs were built into this page.</p>}
          {GRAPHS.map((g) => {
            const s = summary(g);
            return (
              <button key={g.name} type="button" className="gallery-item" onClick={() => {
                setOpen(false);
                openExample(env, g);
              }}>
                <span className="gallery-title">{s.title} <code>{g.name}.json</code></span>
                <span className="gallery-text">{s.text}</span>
                <span className="gallery-meta">{s.nodes} nodes</span>
              </button>
            );
          })}
        </div>
      )}
    </div>
  );
}

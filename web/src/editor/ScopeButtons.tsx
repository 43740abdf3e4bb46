/** The inspector's list of the selected node's outputs, each with a scope toggle. */
import { useStore } from 'zustand';
import type { CatalogPort } from '../document/catalog';
import { useEditor } from '../document/context';
import { PORT_COLORS } from './ports';

export function ScopeButtons({ node, outputs }: { node: string; outputs: CatalogPort[] }) {
  const { scopes } = useEditor();
  useStore(scopes.state); // re-render when the scoped ports change
  if (!outputs.length) return null;
  return (
    <div className="scope-buttons" aria-label="Scope outputs">
      <span className="scope-buttons-title">Scope</span>
      {outputs.map((p) => {
        const ref = `${node}.${p.name}`;
        const on = scopes.has(ref);
        return (
          <button key={p.name} type="button" className={`mini-btn toggle${on ? ' on' : ''}`} aria-pressed={on}
            aria-label={`Scope ${ref}`} title={on ? `Remove ${ref} from the scope` : `Plot ${ref} in the scope`}
            onClick={() => (on ? scopes.remove(ref) : scopes.add(ref))}>
            <i className="port-chip" style={{ background: PORT_COLORS[p.type] }} />
            {p.name}
          </button>
        );
      })}
    </div>
  );
}

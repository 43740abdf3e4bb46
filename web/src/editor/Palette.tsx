/** The searchable node palette, generated from the catalog (Shift+A, double-click, or a
 *  wire dropped on the canvas: then only nodes with a compatible socket are offered). */
import { useMemo, useState, type KeyboardEvent } from 'react';
import type { Catalog, CatalogNode } from './catalog';
import { PORT_COLORS } from './ports';
import { compatiblePort } from './rules';
import type { PortType } from './types';

export interface PaletteFilter {
  type: PortType;
  /** Which side of the new node the wire attaches to. */
  side: 'inputs' | 'outputs';
}

export function paletteItems(catalog: Catalog, query: string, filter: PaletteFilter | null): CatalogNode[] {
  const q = query.trim().toLowerCase();
  return catalog.nodes
    .filter((n) => n.type !== 'template')
    .filter((n) => !filter || compatiblePort(catalog, n[filter.side], filter.type, filter.side) !== null)
    .filter((n) => !q || n.type.includes(q) || n.category.includes(q) || n.doc.toLowerCase().includes(q))
    .sort((a, b) => rank(a, q) - rank(b, q));
}

/** Name matches first, the start of the name before the middle. */
function rank(n: CatalogNode, q: string): number {
  if (!q) return 0;
  if (n.type === q) return 0;
  if (n.type.startsWith(q)) return 1;
  if (n.type.includes(q)) return 2;
  return 3;
}

export function Palette({ catalog, at, filter, onPick, onClose }: {
  catalog: Catalog;
  at: { x: number; y: number };
  filter: PaletteFilter | null;
  onPick: (type: string) => void;
  onClose: () => void;
}) {
  const [query, setQuery] = useState('');
  const [active, setActive] = useState(0);
  const items = useMemo(() => paletteItems(catalog, query, filter), [catalog, query, filter]);
  const cur = Math.min(active, Math.max(0, items.length - 1));

  const onKey = (e: KeyboardEvent) => {
    e.stopPropagation(); // typing here is not a shortcut
    if (e.key === 'Escape') onClose();
    else if (e.key === 'ArrowDown') {
      e.preventDefault();
      setActive((cur + 1) % Math.max(1, items.length));
    } else if (e.key === 'ArrowUp') {
      e.preventDefault();
      setActive((cur - 1 + items.length) % Math.max(1, items.length));
    } else if (e.key === 'Enter' && items[cur]) {
      e.preventDefault();
      onPick(items[cur].type);
    }
  };

  return (
    <div className="palette" role="dialog" aria-label="Add node" style={{ left: at.x, top: at.y }}
      onPointerDown={(e) => e.stopPropagation()} onDoubleClick={(e) => e.stopPropagation()}>
      <input
        autoFocus
        className="palette-search"
        placeholder={filter ? `Nodes taking ${filter.type}…` : 'Search nodes…'}
        aria-label="Search nodes"
        value={query}
        onChange={(e) => {
          setQuery(e.target.value);
          setActive(0);
        }}
        onKeyDown={onKey}
        onBlur={(e) => {
          if (!e.currentTarget.parentElement?.contains(e.relatedTarget as Node | null)) onClose();
        }}
      />
      <ul className="palette-list" role="listbox" aria-label="Node types">
        {items.map((n, i) => (
          <li key={n.type} role="option" aria-selected={i === cur} className={i === cur ? 'active' : ''}
            onMouseEnter={() => setActive(i)} onMouseDown={(e) => e.preventDefault()} onClick={() => onPick(n.type)} title={n.doc}>
            <span className={`cat-dot cat-${n.category}`} />
            <span className="palette-type">{n.type}</span>
            <span className="palette-ports">
              {n.outputs.map((p) => (
                <i key={p.name} style={{ background: PORT_COLORS[p.type] }} />
              ))}
            </span>
            <span className="palette-cat">{n.category}</span>
          </li>
        ))}
        {items.length === 0 && <li className="palette-empty">No node matches</li>}
      </ul>
    </div>
  );
}

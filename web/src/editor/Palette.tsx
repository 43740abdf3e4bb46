/** The searchable node palette, generated from the catalog and the file's templates
 *  (Shift+A, double-click, or a wire dropped on the canvas: then only nodes with a
 *  compatible socket are offered). */
import { useMemo, useState, type KeyboardEvent } from 'react';
import type { Catalog, CatalogNode, CatalogPort } from '../document/catalog';
import type { TemplateDef } from '../document/types';
import { PORT_COLORS } from './ports';
import { compatiblePort } from './rules';
import type { PortType } from '../document/types';

export interface PaletteFilter {
  type: PortType;
  /** Which side of the new node the wire attaches to. */
  side: 'inputs' | 'outputs';
}

/** One entry: a catalog node type, or an instance of one of the file's templates. */
export interface PaletteItem {
  /** What is searched and shown: the type, or the template's id. */
  name: string;
  category: string;
  doc: string;
  inputs: CatalogPort[];
  outputs: CatalogPort[];
  /** Set for a template instance. */
  template?: string;
}

function templateItem(t: TemplateDef): PaletteItem {
  const port = (name: string): CatalogPort => ({ name, type: 'any' });
  return {
    name: t.id,
    category: 'template',
    doc: typeof t.description === 'string' && t.description ? t.description : `an instance of template "${t.id}"`,
    inputs: (t.inputs ?? []).map((p) => port(p.name)),
    outputs: (t.outputs ?? []).map((p) => port(p.name)),
    template: t.id,
  };
}

export function paletteItems(catalog: Catalog, query: string, filter: PaletteFilter | null, templates: TemplateDef[] = []): PaletteItem[] {
  const q = query.trim().toLowerCase();
  const nodes: PaletteItem[] = catalog.nodes
    .filter((n: CatalogNode) => n.type !== 'template')
    .map((n) => ({ name: n.type, category: n.category, doc: n.doc, inputs: n.inputs, outputs: n.outputs }));
  return [...nodes, ...templates.map(templateItem)]
    .filter((n) => !filter || compatiblePort(catalog, n[filter.side], filter.type, filter.side) !== null)
    .filter((n) => !q || n.name.toLowerCase().includes(q) || n.category.includes(q) || n.doc.toLowerCase().includes(q))
    .sort((a, b) => rank(a, q) - rank(b, q));
}

/** Name matches first, the start of the name before the middle. */
function rank(n: PaletteItem, q: string): number {
  if (!q) return 0;
  const name = n.name.toLowerCase();
  if (name === q) return 0;
  if (name.startsWith(q)) return 1;
  if (name.includes(q)) return 2;
  return 3;
}

export function Palette({ catalog, templates, at, filter, onPick, onClose }: {
  catalog: Catalog;
  templates: TemplateDef[];
  at: { x: number; y: number };
  filter: PaletteFilter | null;
  onPick: (item: PaletteItem) => void;
  onClose: () => void;
}) {
  const [query, setQuery] = useState('');
  const [active, setActive] = useState(0);
  const items = useMemo(() => paletteItems(catalog, query, filter, templates), [catalog, query, filter, templates]);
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
      onPick(items[cur]);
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
          <li key={`${n.template ? 't:' : ''}${n.name}`} role="option" aria-selected={i === cur} className={i === cur ? 'active' : ''}
            onMouseEnter={() => setActive(i)} onMouseDown={(e) => e.preventDefault()} onClick={() => onPick(n)} title={n.doc}>
            <span className={`cat-dot cat-${n.category}`} />
            <span className="palette-type">{n.name}</span>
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

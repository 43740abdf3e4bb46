/** Find (Ctrl+F in the canvas): type part of an id, label, type or channel; Enter or a
 *  click jumps to the node (centred and selected); Escape closes. */
import { useId, useMemo, useState, type KeyboardEvent } from 'react';
import { useEditor } from '../document/context';
import { useDoc } from '../document/hooks';
import { findNodes } from './findNodes';

export function FindBox({ onJump, onClose }: { onJump: (id: string) => void; onClose: (refocus: boolean) => void }) {
  const { store, core } = useEditor();
  const doc = useDoc(store);
  const [query, setQuery] = useState('');
  const [active, setActive] = useState(0);
  const hits = useMemo(() => findNodes(core.catalog, doc, query), [core, doc, query]);
  const list = useId();
  const at = Math.min(active, hits.length - 1);

  const onKeyDown = (e: KeyboardEvent) => {
    e.stopPropagation(); // typed keys are the query's, not the canvas's shortcuts
    if (e.key === 'Escape') {
      e.preventDefault();
      onClose(true);
    } else if (e.key === 'Enter' && hits[at]) {
      e.preventDefault();
      onJump(hits[at].id);
    } else if (e.key === 'ArrowDown' || e.key === 'ArrowUp') {
      e.preventDefault();
      if (hits.length) setActive((at + (e.key === 'ArrowDown' ? 1 : hits.length - 1)) % hits.length);
    }
  };

  return (
    <div className="find-box" role="search" aria-label="Find a node">
      <input
        autoFocus
        type="search"
        role="combobox"
        aria-label="Find node by id, label, type or channel"
        aria-expanded={hits.length > 0}
        aria-controls={list}
        aria-activedescendant={hits[at] ? `${list}-${at}` : undefined}
        placeholder="Find node: id, label, type, channel"
        value={query}
        onChange={(e) => {
          setQuery(e.target.value);
          setActive(0);
        }}
        onKeyDown={onKeyDown}
        onBlur={(e) => !e.currentTarget.parentElement?.contains(e.relatedTarget) && onClose(false)}
      />
      {query.trim() && (
        <ul id={list} role="listbox" aria-label="Matching nodes">
          {hits.length === 0 && <li className="find-none">No node matches</li>}
          {hits.map((h, i) => (
            <li key={h.id} id={`${list}-${i}`} role="option" aria-selected={i === at} data-find-hit={h.id}
              onMouseDown={(e) => {
                e.preventDefault(); // keep the focus in the field until the jump
                onJump(h.id);
              }}>
              <span className="find-title">{h.title}</span>
              <span className="find-what">{h.field === 'id' && h.title === h.id ? h.type : `${h.field}: ${h.text}`}</span>
            </li>
          ))}
        </ul>
      )}
    </div>
  );
}

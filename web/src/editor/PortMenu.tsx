/** The context menu of a socket (right-click): add it to the scope or take it off. */
import { useEffect, useRef } from 'react';
import { useEditor } from '../document/context';
import { useDoc } from '../document/hooks';
import { scopeTarget } from './scopeRef';

export interface PortMenuState {
  ref: string;
  side: 'source' | 'target';
  at: { x: number; y: number };
}

export function PortMenu({ menu, onClose }: { menu: PortMenuState; onClose: () => void }) {
  const { store, scopes } = useEditor();
  const doc = useDoc(store);
  const box = useRef<HTMLDivElement>(null);
  const target = scopeTarget(doc, menu.ref, menu.side);
  useEffect(() => {
    box.current?.querySelector('button')?.focus();
    const away = (e: PointerEvent) => {
      if (!box.current?.contains(e.target as Node)) onClose();
    };
    window.addEventListener('pointerdown', away, true);
    return () => window.removeEventListener('pointerdown', away, true);
  }, [onClose]);
  const scoped = 'ref' in target && scopes.has(target.ref);
  return (
    <div ref={box} className="port-menu" role="menu" aria-label={`Socket ${menu.ref}`} style={{ left: menu.at.x, top: menu.at.y }}
      onKeyDown={(e) => {
        e.stopPropagation();
        if (e.key === 'Escape') onClose();
      }}>
      <div className="port-menu-title">{menu.ref}</div>
      {'error' in target ? (
        <div className="port-menu-note">{target.error}</div>
      ) : (
        <button type="button" role="menuitem" onClick={() => {
          if (scoped) scopes.remove(target.ref);
          else scopes.add(target.ref, target.label);
          onClose();
        }}>
          {scoped ? 'Remove from scope' : 'Add to scope'}
        </button>
      )}
    </div>
  );
}

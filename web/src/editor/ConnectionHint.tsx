/** While a wire is dragged over a socket the core would refuse, says why, by the pointer. */
import { useConnection, useReactFlow } from '@xyflow/react';
import type { RefObject } from 'react';
import { useEditor } from '../document/context';
import { checkConnection } from './rules';

export function ConnectionHint({ container }: { container: RefObject<HTMLDivElement | null> }) {
  const c = useConnection();
  const { store, core } = useEditor();
  const rf = useReactFlow();
  if (!c.inProgress || !c.toHandle || c.isValid !== false || !container.current) return null;
  const a = { node: c.fromHandle.nodeId, port: c.fromHandle.id ?? '' };
  const b = { node: c.toHandle.nodeId, port: c.toHandle.id ?? '' };
  const [from, to] = c.fromHandle.type === 'source' ? [a, b] : [b, a];
  const v = checkConnection(core, store.getDoc(), from, to);
  const reason = v.ok ? 'connect an output to an input' : v.reason;
  const p = rf.flowToScreenPosition(c.to);
  const box = container.current.getBoundingClientRect();
  const x = p.x - box.left;
  // near the right edge the hint opens to the left of the pointer
  const side = x > box.width - 240 ? { right: box.width - x + 14 } : { left: x + 14 };
  return (
    <div className="wire-hint" role="tooltip" style={{ ...side, top: p.y - box.top + 14 }}>
      {reason}
    </div>
  );
}

/**
 * The ▾/▸ at the left of a node's or frame's header (Blender's collapse arrow). A drag that
 * starts on it still moves the node, as anywhere on the header; only a click toggles.
 */
import { useRef } from 'react';

export function CollapseToggle({ collapsed, what, onToggle }: { collapsed: boolean; what: 'node' | 'frame'; onToggle: () => void }) {
  const down = useRef<{ x: number; y: number } | null>(null);
  return (
    <button
      type="button"
      className="collapse-toggle"
      aria-label={`${collapsed ? 'Expand' : 'Collapse'} ${what}`}
      aria-expanded={!collapsed}
      title={collapsed ? 'Expand (H)' : 'Collapse to the header (H)'}
      onPointerDown={(e) => (down.current = { x: e.clientX, y: e.clientY })}
      onClick={(e) => {
        const d = down.current;
        down.current = null;
        if (d && Math.hypot(e.clientX - d.x, e.clientY - d.y) > 4) return; // the end of a drag
        onToggle();
      }}
      onDoubleClick={(e) => e.stopPropagation()}
    >
      {collapsed ? '▸' : '▾'}
    </button>
  );
}

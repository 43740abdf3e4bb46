/** A horizontal splitter that resizes the panel below it (pointer drag or arrow keys). */
import { useRef, type KeyboardEvent, type PointerEvent } from 'react';

export function Splitter({ height, onChange, min = 140, label }: { height: number; onChange: (h: number) => void; min?: number; label: string }) {
  const start = useRef<{ y: number; h: number } | null>(null);
  const clamp = (h: number) => Math.max(min, Math.min(window.innerHeight - 200, h));
  return (
    <div
      className="splitter"
      role="separator"
      aria-orientation="horizontal"
      aria-label={label}
      aria-valuenow={Math.round(height)}
      tabIndex={0}
      onPointerDown={(e: PointerEvent<HTMLDivElement>) => {
        start.current = { y: e.clientY, h: height };
        e.currentTarget.setPointerCapture(e.pointerId);
      }}
      onPointerMove={(e) => start.current && onChange(clamp(start.current.h + start.current.y - e.clientY))}
      onPointerUp={() => (start.current = null)}
      onKeyDown={(e: KeyboardEvent) => {
        if (e.key === 'ArrowUp' || e.key === 'ArrowDown') {
          e.preventDefault();
          e.stopPropagation();
          onChange(clamp(height + (e.key === 'ArrowUp' ? 24 : -24)));
        }
      }}
    />
  );
}

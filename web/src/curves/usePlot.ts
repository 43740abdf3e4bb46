/** Plot plumbing shared by the curve editors: the element's size and pointer drags. */
import { useCallback, useEffect, useRef, useState, type PointerEvent as ReactPointerEvent, type RefObject } from 'react';

export function useSize(el: RefObject<Element | null>): { w: number; h: number } {
  const [size, setSize] = useState({ w: 0, h: 0 });
  useEffect(() => {
    const e = el.current;
    if (!e) return;
    const ro = new ResizeObserver(() => {
      const r = e.getBoundingClientRect();
      setSize((s) => (s.w === Math.round(r.width) && s.h === Math.round(r.height) ? s : { w: Math.round(r.width), h: Math.round(r.height) }));
    });
    ro.observe(e);
    return () => ro.disconnect();
  }, [el]);
  return size;
}

export interface DragHandlers {
  move(x: number, y: number, e: PointerEvent): void;
  end?(): void;
}

/** Pointer drags on an svg: `start` from any element's pointerdown, moves in svg pixels. */
export function useDrag(svg: RefObject<SVGSVGElement | null>) {
  const current = useRef<DragHandlers | null>(null);
  const [dragging, setDragging] = useState(false);
  const local = useCallback(
    (e: { clientX: number; clientY: number }) => {
      const r = svg.current!.getBoundingClientRect();
      return { x: e.clientX - r.left, y: e.clientY - r.top };
    },
    [svg],
  );
  const start = useCallback(
    (e: ReactPointerEvent, h: DragHandlers) => {
      e.stopPropagation();
      e.preventDefault();
      svg.current?.setPointerCapture(e.pointerId);
      svg.current?.focus({ preventScroll: true });
      current.current = h;
      setDragging(true);
    },
    [svg],
  );
  const bind = {
    onPointerMove: (e: ReactPointerEvent) => {
      if (!current.current) return;
      const p = local(e);
      current.current.move(p.x, p.y, e.nativeEvent);
    },
    onPointerUp: (e: ReactPointerEvent) => {
      if (!current.current) return;
      svg.current?.releasePointerCapture(e.pointerId);
      current.current.end?.();
      current.current = null;
      setDragging(false);
    },
  };
  return { start, bind, local, dragging };
}

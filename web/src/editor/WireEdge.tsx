/**
 * A wire: React Flow's curve, or one through its reroute points when it has some. A point
 * is a dot: drag it to move it (one undo step when released), double-click it or press
 * Delete while it has the focus to remove it. Double-click or Alt+click the wire to add one.
 */
import { BaseEdge, EdgeLabelRenderer, getBezierPath, useReactFlow, type Edge, type EdgeProps } from '@xyflow/react';
import { memo, useState, type KeyboardEvent, type MouseEvent, type PointerEvent } from 'react';
import { useEditor } from '../document/context';
import { insertIndex, type Point } from '../document/editorData';
import type { WireData } from './flowModel';
import { wirePath } from './wirePath';

export type WireFlowEdge = Edge<WireData, 'wire'>;

export const WireEdge = memo(function WireEdge(props: EdgeProps<WireFlowEdge>) {
  const { id, sourceX, sourceY, targetX, targetY, sourcePosition, targetPosition, style, data } = props;
  const { store } = useEditor();
  const rf = useReactFlow();
  const [drag, setDrag] = useState<{ index: number; at: Point } | null>(null);
  const stored = data?.points ?? [];
  const points = drag ? stored.map((p, i) => (i === drag.index ? drag.at : p)) : stored;
  const source: Point = [sourceX, sourceY];
  const target: Point = [targetX, targetY];
  const path = points.length
    ? wirePath(source, points, target)
    : getBezierPath({ sourceX, sourceY, sourcePosition, targetX, targetY, targetPosition })[0];

  const add = (e: MouseEvent) => {
    if (!data) return;
    e.stopPropagation();
    const f = rf.screenToFlowPosition({ x: e.clientX, y: e.clientY });
    const at: Point = [f.x, f.y];
    store.addReroute(data.wire, insertIndex(stored, source, target, at), at);
  };
  const flowAt = (e: PointerEvent): Point => {
    const f = rf.screenToFlowPosition({ x: e.clientX, y: e.clientY });
    return [f.x, f.y];
  };
  const dot = (p: Point, i: number) => (
    <button
      key={i}
      type="button"
      className={`reroute nodrag nopan${drag?.index === i ? ' dragging' : ''}`}
      style={{ transform: `translate(-50%, -50%) translate(${p[0]}px, ${p[1]}px)` }}
      aria-label={`Reroute point ${i + 1} of wire ${data?.wire.from} to ${data?.wire.to}`}
      title="Drag to move; double-click or Delete to remove"
      data-reroute={`${id}#${i}`}
      onPointerDown={(e) => {
        if (e.button !== 0) return;
        e.stopPropagation();
        e.currentTarget.setPointerCapture(e.pointerId);
        e.currentTarget.focus();
        setDrag({ index: i, at: p });
      }}
      onPointerMove={(e) => drag?.index === i && setDrag({ index: i, at: flowAt(e) })}
      onPointerUp={(e) => {
        if (drag?.index !== i || !data) return;
        setDrag(null);
        store.moveReroute(data.wire, i, flowAt(e));
      }}
      onDoubleClick={(e) => {
        e.stopPropagation();
        if (data) store.removeReroute(data.wire, i);
      }}
      onKeyDown={(e: KeyboardEvent) => {
        if ((e.key === 'Delete' || e.key === 'Backspace') && data) {
          e.preventDefault();
          e.stopPropagation(); // not the canvas's delete, not the app's reset
          store.removeReroute(data.wire, i);
        }
      }}
    />
  );
  return (
    <>
      <g onDoubleClick={add} onClick={(e) => e.altKey && add(e)}>
        <BaseEdge id={id} path={path} style={style} interactionWidth={16} />
      </g>
      {points.length > 0 && <EdgeLabelRenderer>{points.map(dot)}</EdgeLabelRenderer>}
    </>
  );
});

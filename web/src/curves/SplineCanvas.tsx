/**
 * The spline plot: the curve as the core samples it, its keys and the selected key's
 * tangent handles. Drag a key (snapped to the grid unless Shift is held), drag a handle to
 * set the slope (Alt: only that side), Ctrl+click to add a key, click empty space to
 * deselect. Every change is one edit of the node's points.
 */
import { useRef } from 'react';
import type { CurveSamples, Knot } from '../document/core';
import type { SimClient } from '../sim/SimClient';
import { addKey, moveKey, setSlope, type SplinePoint } from './curveEdit';
import { fromX, fromY, grid, handlePoint, slopeFromHandle, snap, toX, toY, type View } from './curveView';
import { CurvePath } from './CurvePath';
import { Playhead } from './Playhead';
import { PlotGrid } from './PlotGrid';
import { useDrag } from './usePlot';

export interface SplineCanvasProps {
  client: SimClient;
  nodeId: string;
  view: View;
  samples: CurveSamples;
  points: SplinePoint[];
  duration: number;
  selected: number | null;
  snapOn: boolean;
  onSelect(i: number | null): void;
  /** A new points list; `gesture` groups the edits of one drag into one undo step. */
  onEdit(points: SplinePoint[], gesture: string): void;
  onDragging(on: boolean): void;
}

let gestures = 0;

export function SplineCanvas(p: SplineCanvasProps) {
  const svg = useRef<SVGSVGElement>(null);
  const { start, bind, local } = useDrag(svg);
  const { view, samples, points, duration } = p;
  const g = grid(view);
  const knots: Knot[] = samples.knots ?? [];
  const snapT = (t: number, free: boolean) => (p.snapOn && !free ? snap(t, g.dt) : t);
  const snapV = (v: number, free: boolean) => (p.snapOn && !free ? snap(v, g.dv) : v);

  const dragKey = (e: React.PointerEvent, i: number) => {
    p.onSelect(i);
    const gesture = `curve-key:${++gestures}`;
    p.onDragging(true);
    let pts = points;
    start(e, {
      move: (x, y, ev) => {
        pts = moveKey(pts, i, snapT(fromX(view, x), ev.shiftKey), snapV(fromY(view, y), ev.shiftKey), duration);
        p.onEdit(pts, gesture);
      },
      end: () => p.onDragging(false),
    });
  };

  const dragHandle = (e: React.PointerEvent, i: number, side: 'in' | 'out') => {
    const k = knots[i];
    if (!k) return;
    const gesture = `curve-tangent:${++gestures}`;
    p.onDragging(true);
    let pts = points;
    start(e, {
      move: (x, y, ev) => {
        pts = setSlope(pts, i, side, slopeFromHandle(view, k.t, k.v, x, y, side), ev.altKey);
        p.onEdit(pts, gesture);
      },
      end: () => p.onDragging(false),
    });
  };

  const onBackground = (e: React.PointerEvent) => {
    if (!(e.ctrlKey || e.metaKey)) {
      p.onSelect(null);
      return;
    }
    const at = local(e);
    const added = addKey(points, snapT(fromX(view, at.x), e.shiftKey), snapV(fromY(view, at.y), e.shiftKey), duration);
    if (!added) return;
    p.onEdit(added.points, `curve-add:${++gestures}`);
    p.onSelect(added.index);
  };

  const sel = p.selected !== null ? knots[p.selected] : undefined;
  return (
    <svg ref={svg} className="curve-svg" width={view.w} height={view.h} tabIndex={-1} {...bind} aria-label="Spline curve" role="img">
      <rect className="plot-bg" width={view.w} height={view.h} onPointerDown={onBackground} />
      <PlotGrid view={view} duration={duration} />
      <CurvePath view={view} times={samples.times} values={samples.values} duration={duration} />
      {sel && !sel.step && (
        <Handles view={view} k={sel} index={p.selected!} onDrag={dragHandle} />
      )}
      {sel?.step && <Handles view={view} k={sel} index={p.selected!} onDrag={dragHandle} only="in" />}
      {knots.map((k, i) => (
        <circle key={i} className={`key${i === p.selected ? ' selected' : ''}${k.step ? ' step' : ''}`} cx={toX(view, k.t)} cy={toY(view, k.v)} r={5}
          data-key={i} data-t={k.t} data-v={k.v} onPointerDown={(e) => dragKey(e, i)} />
      ))}
      <Playhead client={p.client} node={p.nodeId} view={view} />
    </svg>
  );
}

function Handles({ view, k, index, onDrag, only }: {
  view: View;
  k: Knot;
  index: number;
  onDrag(e: React.PointerEvent, i: number, side: 'in' | 'out'): void;
  only?: 'in';
}) {
  const x = toX(view, k.t);
  const y = toY(view, k.v);
  const sides: ('in' | 'out')[] = only ? [only] : ['in', 'out'];
  return (
    <g className="handles">
      {sides.map((side) => {
        const h = handlePoint(view, k.t, k.v, side === 'in' ? k.in : k.out, side);
        return (
          <g key={side}>
            <line className="handle-line" x1={x} y1={y} x2={h.x} y2={h.y} />
            <circle className="handle" cx={h.x} cy={h.y} r={4} data-handle={side} data-slope={side === 'in' ? k.in : k.out}
              onPointerDown={(e) => onDrag(e, index, side)} />
          </g>
        );
      })}
    </g>
  );
}

/**
 * A step function as 0/1 holds (the core's exact intervals) with draggable edges at its
 * points. Drag an edge in time (snapped unless Shift), Ctrl+click inside a hold to add an
 * edge there, click a hold to select the point that starts it, double-click to flip it.
 */
import { useRef } from 'react';
import type { CurveSamples } from '../document/core';
import type { SimClient } from '../sim/SimClient';
import { addEdge, flipHold, holdAt, moveEdge, type StepPoint } from './curveEdit';
import { fromX, grid, snap, toX, toY, type View } from './curveView';
import { Playhead } from './Playhead';
import { PlotGrid } from './PlotGrid';
import { useDrag } from './usePlot';

export interface StepCanvasProps {
  client: SimClient;
  nodeId: string;
  view: View;
  samples: CurveSamples;
  points: StepPoint[];
  duration: number;
  selected: number | null;
  snapOn: boolean;
  onSelect(i: number | null): void;
  onEdit(points: StepPoint[], gesture: string): void;
  onDragging(on: boolean): void;
}

let gestures = 0;
const LABELS = { 0: '0 low', 1: '1 high' };

export function StepCanvas(p: StepCanvasProps) {
  const svg = useRef<SVGSVGElement>(null);
  const { start, bind, local } = useDrag(svg);
  const { view, samples, points, duration } = p;
  const g = grid(view);
  const intervals = samples.intervals ?? [];
  const holding = (t: number) => intervals.find((iv) => iv.start <= t && t < iv.end)?.value ?? false;

  const dragEdge = (e: React.PointerEvent, i: number) => {
    p.onSelect(i);
    const gesture = `step-edge:${++gestures}`;
    p.onDragging(true);
    let pts = points;
    start(e, {
      move: (x, _y, ev) => {
        const t = fromX(view, x);
        pts = moveEdge(pts, i, p.snapOn && !ev.shiftKey ? snap(t, g.dt) : t, duration);
        p.onEdit(pts, gesture);
      },
      end: () => p.onDragging(false),
    });
  };

  const onBackground = (e: React.PointerEvent) => {
    const at = local(e);
    const raw = fromX(view, at.x);
    const t = p.snapOn && !e.shiftKey ? snap(raw, g.dt) : raw;
    if (e.ctrlKey || e.metaKey) {
      const added = addEdge(points, t, holding(t), duration);
      if (!added) return;
      p.onEdit(added.points, `step-add:${++gestures}`);
      p.onSelect(added.index);
      return;
    }
    const k = raw >= 0 && raw <= duration ? holdAt(points, raw) : -1;
    p.onSelect(k >= 0 ? k : null);
  };

  const y0 = toY(view, 0);
  const y1 = toY(view, 1);
  let d = '';
  intervals.forEach((iv, i) => {
    const y = iv.value ? y1 : y0;
    d += `${i ? 'L' : 'M'}${toX(view, iv.start).toFixed(1)},${y.toFixed(1)}L${toX(view, iv.end).toFixed(1)},${y.toFixed(1)}`;
  });
  return (
    <svg ref={svg} className="curve-svg" width={view.w} height={view.h} tabIndex={-1} {...bind} aria-label="Step function" role="img">
      <rect className="plot-bg" width={view.w} height={view.h} onPointerDown={onBackground}
        onDoubleClick={(e) => {
          const k = holdAt(points, fromX(view, local(e).x));
          if (k >= 0) p.onEdit(flipHold(points, k), `step-flip:${++gestures}`);
        }} />
      <PlotGrid view={view} duration={duration} valueLabels={LABELS} />
      {intervals.filter((iv) => iv.value).map((iv, i) => (
        <rect key={i} className="hold-high" x={toX(view, iv.start)} y={y1} width={Math.max(0, toX(view, iv.end) - toX(view, iv.start))} height={y0 - y1} pointerEvents="none" />
      ))}
      <path className="curve-main step-line" d={d} pointerEvents="none" data-testid="curve-path" />
      {points.map((pt, i) => (
        <g key={i} className={`edge${i === p.selected ? ' selected' : ''}`} data-edge={i} data-t={pt.t} onPointerDown={(e) => dragEdge(e, i)}>
          <line className="edge-hit" x1={toX(view, pt.t)} x2={toX(view, pt.t)} y1={0} y2={view.h} />
          <line className="edge-line" x1={toX(view, pt.t)} x2={toX(view, pt.t)} y1={y1 - 6} y2={y0 + 6} />
          <rect className="edge-grip" x={toX(view, pt.t) - 4} y={(y0 + y1) / 2 - 8} width={8} height={16} rx={2} />
        </g>
      ))}
      <Playhead client={p.client} node={p.nodeId} view={view} />
    </svg>
  );
}

/**
 * Dense samples (mocap): the curve as the core samples it, with its sample points when
 * there are few. Drag the curve up or down to offset every sample (snapped unless Shift).
 */
import { useRef } from 'react';
import type { CurveSamples } from '../document/core';
import type { SimClient } from '../sim/SimClient';
import { shiftValues } from './curveEdit';
import { fromY, grid, snap, toX, toY, type View } from './curveView';
import { CurvePath } from './CurvePath';
import { Playhead } from './Playhead';
import { PlotGrid } from './PlotGrid';
import { useDrag } from './usePlot';

export interface DenseCanvasProps {
  client: SimClient;
  nodeId: string;
  view: View;
  samples: CurveSamples;
  values: number[];
  duration: number;
  snapOn: boolean;
  onEdit(values: number[], gesture: string): void;
  onDragging(on: boolean): void;
}

let gestures = 0;

export function DenseCanvas(p: DenseCanvasProps) {
  const svg = useRef<SVGSVGElement>(null);
  const { start, bind, local } = useDrag(svg);
  const { view, samples, values, duration } = p;
  const g = grid(view);

  const dragCurve = (e: React.PointerEvent) => {
    const from = fromY(view, local(e).y);
    const base = values;
    const gesture = `dense-offset:${++gestures}`;
    p.onDragging(true);
    start(e, {
      move: (_x, y, ev) => {
        const dv = fromY(view, y) - from;
        p.onEdit(shiftValues(base, p.snapOn && !ev.shiftKey ? snap(dv, g.dv) : dv), gesture);
      },
      end: () => p.onDragging(false),
    });
  };

  const step = values.length > 1 ? duration / (values.length - 1) : duration;
  return (
    <svg ref={svg} className="curve-svg" width={view.w} height={view.h} tabIndex={-1} {...bind} aria-label="Dense curve" role="img">
      <rect className="plot-bg" width={view.w} height={view.h} onPointerDown={dragCurve} />
      <PlotGrid view={view} duration={duration} />
      <CurvePath view={view} times={samples.times} values={samples.values} duration={duration} />
      {values.length <= 200 &&
        values.map((v, i) => <circle key={i} className="sample" cx={toX(view, i * step)} cy={toY(view, v)} r={2} pointerEvents="none" />)}
      <Playhead client={p.client} node={p.nodeId} view={view} />
    </svg>
  );
}

/** A sampled curve as two paths: the trajectory itself up to its end, and (dimmer) what
 *  its loop mode makes of the time after it. */
import { toX, toY, type View } from './curveView';

function path(view: View, times: number[], values: number[], from: number, to: number): string {
  let d = '';
  for (let i = from; i < to; i++) {
    if (!Number.isFinite(values[i])) continue;
    d += `${d ? 'L' : 'M'}${toX(view, times[i]).toFixed(1)},${toY(view, values[i]).toFixed(1)}`;
  }
  return d;
}

export function CurvePath({ view, times, values, duration, className = '' }: {
  view: View;
  times: number[];
  values: number[];
  duration: number;
  className?: string;
}) {
  let split = times.findIndex((t) => t > duration);
  if (split < 0) split = times.length;
  return (
    <g className={`curve ${className}`} pointerEvents="none">
      <path className="curve-after" d={path(view, times, values, Math.max(0, split - 1), times.length)} />
      <path className="curve-main" d={path(view, times, values, 0, split)} data-testid="curve-path" />
    </g>
  );
}

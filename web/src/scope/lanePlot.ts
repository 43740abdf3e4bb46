/**
 * One scope lane drawn by uPlot: a line per component (bool as steps), the time grid of the
 * timeline's seconds, the lane's value range and the cursor at the frame being viewed.
 * The view (window, range, cursor) is set from LaneData each time it changes; uPlot's own
 * zoom, legend and hover cursor are off (pressing on a lane scrubs instead).
 */
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { niceStep, ticks } from '../timeline/track';
import type { LaneData } from './lanes';

export const LANE_COLORS = ['#ff6b6b', '#4cc38a', '#5aa2ff'];
const SCALAR_COLOR = '#e8c15a';
const BOOL_COLOR = '#e86fb4';
const GRID = '#262a31';
const TEXT = '#7c8492';
const FONT = '10px ui-monospace, monospace';
const PAD = 4;

export interface LaneView {
  data: LaneData;
  span: [number, number];
  cursor: number;
}

/** A uPlot for a lane of `kind`; `axis`: the lane that shows the seconds under it. */
export function makeLanePlot(el: HTMLElement, kind: LaneData['kind'], axis: boolean, view: () => LaneView, size: { width: number; height: number }): uPlot {
  const n = kind === 'vec3' ? 3 : 1;
  const color = (k: number) => (kind === 'vec3' ? LANE_COLORS[k] : kind === 'bool' ? BOOL_COLOR : SCALAR_COLOR);
  const series: uPlot.Series[] = [{}];
  for (let k = 0; k < n; k++) {
    series.push({ stroke: color(k), width: 1.5, points: { show: false }, ...(kind === 'bool' ? { paths: uPlot.paths.stepped!({ align: 1 }) } : {}) });
  }
  return new uPlot(
    {
      ...size,
      padding: [PAD, 0, axis ? 0 : PAD, 0],
      legend: { show: false },
      cursor: { show: false, drag: { x: false, y: false } },
      scales: {
        x: { time: false, range: () => view().span },
        y: { range: () => [view().data.min, view().data.max] },
      },
      axes: [
        {
          // the timeline's seconds, so a lane lines up with the track below it
          splits: (_u, _i, min, max) => ticks(Math.max(0, min), max, niceStep(max - min, 6)),
          values: (_u, splits) => splits.map((t) => (axis ? `${Number(t.toFixed(2))}s` : '')),
          size: axis ? 14 : 0,
          gap: 0,
          font: FONT,
          stroke: TEXT,
          grid: { stroke: GRID, width: 1 },
          ticks: { show: false },
        },
        { show: false },
      ],
      series,
      hooks: {
        drawAxes: [(u) => zeroLine(u)],
        draw: [(u) => overlay(u, kind, view().cursor)],
      },
    },
    toAligned(view().data, n),
    el,
  );
}

/** uPlot's data from a lane's: one x array and a y array per component, null for a gap. */
export function toAligned(d: LaneData, n: number): uPlot.AlignedData {
  const ys = Array.from({ length: n }, (_, k) => (d.series[k] ?? []).map((v) => (Number.isFinite(v) ? v : null)));
  return [d.times, ...ys];
}

function zeroLine(u: uPlot): void {
  const [min, max] = [u.scales.y.min ?? 0, u.scales.y.max ?? 0];
  if (!(min < 0 && max > 0)) return;
  const g = u.ctx;
  const y = Math.round(u.valToPos(0, 'y', true)) + 0.5;
  g.save();
  g.strokeStyle = '#3a404a';
  g.lineWidth = uPlot.pxRatio;
  g.beginPath();
  g.moveTo(u.bbox.left, y);
  g.lineTo(u.bbox.left + u.bbox.width, y);
  g.stroke();
  g.restore();
}

/** The value range (so a flat line still says where it is) and the viewed frame's cursor. */
function overlay(u: uPlot, kind: LaneData['kind'], cursor: number): void {
  const g = u.ctx;
  const r = uPlot.pxRatio;
  const { left, top, height } = u.bbox;
  g.save();
  if (kind !== 'missing') {
    const fmt = (v: number) => (Math.abs(v) >= 100 ? v.toFixed(0) : Number(v.toPrecision(3)).toString());
    g.fillStyle = TEXT;
    g.font = `${10 * r}px ui-monospace, monospace`;
    g.textAlign = 'left'; // uPlot leaves its axis labels' alignment behind
    g.textBaseline = 'top';
    g.fillText(kind === 'bool' ? 'on' : fmt(u.scales.y.max ?? 0), left + 3 * r, top);
    g.textBaseline = 'bottom';
    g.fillText(kind === 'bool' ? 'off' : fmt(u.scales.y.min ?? 0), left + 3 * r, top + height);
  }
  const x = Math.round(u.valToPos(cursor, 'x', true)) + 0.5;
  g.strokeStyle = '#ffc940';
  g.lineWidth = r;
  g.beginPath();
  g.moveTo(x, top - PAD * r);
  g.lineTo(x, top + height + PAD * r);
  g.stroke();
  g.restore();
}

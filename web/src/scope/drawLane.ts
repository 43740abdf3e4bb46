/** Canvas drawing of one scope lane (lines per component, bool as filled steps), a time grid
 *  aligned with sim time, and the cursor at the frame being viewed. */
import { niceStep, ticks } from '../timeline/track';
import type { LaneData } from './lanes';

export const LANE_COLORS = ['#ff6b6b', '#4cc38a', '#5aa2ff'];
const SCALAR_COLOR = '#e8c15a';
const BOOL_COLOR = '#e86fb4';

export function drawLane(
  g: CanvasRenderingContext2D,
  w: number,
  h: number,
  d: LaneData,
  [t0, t1]: [number, number],
  cursor: number,
  axis: boolean,
): void {
  g.clearRect(0, 0, w, h);
  const pad = 4;
  const plotH = h - (axis ? 14 : 0);
  const x = (t: number) => ((t - t0) / (t1 - t0)) * w;
  const y = (v: number) => pad + (1 - (v - d.min) / (d.max - d.min)) * (plotH - 2 * pad);
  // time grid (the same seconds as the timeline)
  g.strokeStyle = '#262a31';
  g.fillStyle = '#7c8492';
  g.font = '10px ui-monospace, monospace';
  g.lineWidth = 1;
  for (const t of ticks(Math.max(0, t0), t1, niceStep(t1 - t0, 6))) {
    const px = Math.round(x(t)) + 0.5;
    g.beginPath();
    g.moveTo(px, 0);
    g.lineTo(px, plotH);
    g.stroke();
    if (axis) g.fillText(`${Number(t.toFixed(2))}s`, px + 2, h - 3);
  }
  if (d.min < 0 && d.max > 0) {
    g.strokeStyle = '#3a404a';
    g.beginPath();
    g.moveTo(0, y(0));
    g.lineTo(w, y(0));
    g.stroke();
  }
  g.lineWidth = 1.5;
  d.series.forEach((s, k) => {
    g.strokeStyle = d.kind === 'vec3' ? LANE_COLORS[k] : d.kind === 'bool' ? BOOL_COLOR : SCALAR_COLOR;
    g.beginPath();
    let open = false;
    for (let i = 0; i < s.length; i++) {
      if (!Number.isFinite(s[i])) {
        open = false;
        continue;
      }
      const px = x(d.times[i]);
      const py = y(s[i]);
      if (!open) g.moveTo(px, py);
      else if (d.kind === 'bool') g.lineTo(px, y(s[i - 1]));
      g.lineTo(px, py);
      open = true;
    }
    g.stroke();
  });
  // the lane's value range, so a flat line still says where it is
  if (d.kind !== 'missing') {
    g.fillStyle = '#7c8492';
    const fmt = (v: number) => (Math.abs(v) >= 100 ? v.toFixed(0) : Number(v.toPrecision(3)).toString());
    g.fillText(d.kind === 'bool' ? 'on' : fmt(d.max), 3, pad + 8);
    g.fillText(d.kind === 'bool' ? 'off' : fmt(d.min), 3, plotH - pad);
  }
  g.strokeStyle = '#ffc940';
  g.lineWidth = 1;
  const cx = Math.round(x(cursor)) + 0.5;
  g.beginPath();
  g.moveTo(cx, 0);
  g.lineTo(cx, plotH);
  g.stroke();
}

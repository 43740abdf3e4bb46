/** Small SVG charts of a sampling run: the best-ever cost curve and the descriptor scatter. */
import type { ArchiveView } from './protocol';

const W = 220;
const H = 90;
const PAD = 4;

function scale(values: number[]): (x: number) => number {
  const lo = Math.min(...values);
  const hi = Math.max(...values);
  const span = hi - lo || 1;
  return (x) => (x - lo) / span;
}

/** Best success cost against tries (each point an improvement), as a step line. */
export function BestCurve({ curve, tried }: { curve: [number, number][]; tried: number }) {
  if (!curve.length) return <p className="muted">No success yet.</p>;
  const xs = scale([0, Math.max(tried, curve[curve.length - 1][0])]);
  const ys = scale(curve.map((c) => c[1]));
  const px = (x: number) => PAD + xs(x) * (W - 2 * PAD);
  const py = (y: number) => H - PAD - ys(y) * (H - 2 * PAD);
  let d = '';
  curve.forEach(([x, y], i) => {
    d += i === 0 ? `M${px(x)},${py(y)}` : `H${px(x)}V${py(y)}`;
  });
  d += `H${px(Math.max(tried, curve[curve.length - 1][0]))}`;
  return (
    <svg className="sampler-chart" viewBox={`0 0 ${W} ${H}`} role="img" aria-label="Best cost so far" data-testid="best-curve" data-points={curve.length}>
      <path d={d} fill="none" stroke="currentColor" strokeWidth={1.5} />
      <text x={W - PAD} y={12} textAnchor="end" className="chart-label">
        best {curve[curve.length - 1][1].toPrecision(4)}
      </text>
    </svg>
  );
}

/** Successes in objective space: x the first objective, y the second (or the cost). */
export function Scatter({ archive }: { archive: ArchiveView }) {
  const obj = archive.objectives;
  const idx = (name: string) => archive.descriptors.indexOf(name);
  const xi = obj[0] ? idx(obj[0].name) : -1;
  const yi = obj[1] ? idx(obj[1].name) : -1;
  const pts = archive.samples
    .map((s) => ({ x: s.descriptors[xi] ?? NaN, y: yi >= 0 ? (s.descriptors[yi] ?? NaN) : s.cost, round: s.round }))
    .filter((p) => Number.isFinite(p.x) && Number.isFinite(p.y));
  if (!obj[0]) return null;
  const xs = scale([obj[0].min, obj[0].max, ...pts.map((p) => p.x)]);
  const ys = scale(yi >= 0 ? [obj[1].min, obj[1].max, ...pts.map((p) => p.y)] : pts.map((p) => p.y));
  const px = (x: number) => PAD + xs(x) * (W - 2 * PAD);
  const py = (y: number) => H - PAD - ys(y) * (H - 2 * PAD);
  return (
    <svg className="sampler-chart" viewBox={`0 0 ${W} ${H}`} role="img" aria-label="Descriptors covered" data-testid="scatter" data-points={pts.length}>
      <rect x={px(obj[0].min)} y={PAD} width={px(obj[0].max) - px(obj[0].min)} height={H - 2 * PAD} className="chart-range" />
      {pts.map((p, i) => (
        <circle key={i} cx={px(p.x)} cy={py(p.y)} r={2} className={p.round === 2 ? 'round-two' : 'round-one'} />
      ))}
      <text x={PAD + 2} y={H - PAD - 2} className="chart-label">
        x: {obj[0].name} · y: {yi >= 0 ? obj[1].name : 'cost'}
      </text>
    </svg>
  );
}

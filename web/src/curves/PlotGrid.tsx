/** The curve plot's background: time and value grid with labels, the trajectory's end
 *  and the shaded span after it (what loop / once / hold does there). */
import { grid, toX, toY, type View } from './curveView';

export function PlotGrid({ view, duration, valueLabels }: { view: View; duration: number; valueLabels?: Record<number, string> }) {
  const g = grid(view);
  const end = toX(view, duration);
  return (
    <g className="plot-grid" pointerEvents="none">
      {g.tMinor.map((t) => (
        <line key={`tm${t}`} className="grid-minor" x1={toX(view, t)} x2={toX(view, t)} y1={0} y2={view.h} />
      ))}
      {(valueLabels ? Object.keys(valueLabels).map(Number) : g.vMinor).map((v) => (
        <line key={`vm${v}`} className="grid-minor" x1={0} x2={view.w} y1={toY(view, v)} y2={toY(view, v)} />
      ))}
      {g.t.map((t) => (
        <g key={`t${t}`}>
          <line className="grid-major" x1={toX(view, t)} x2={toX(view, t)} y1={0} y2={view.h} />
          <text className="grid-label" x={toX(view, t) + 3} y={view.h - 4}>{Number(t.toFixed(3))}s</text>
        </g>
      ))}
      {(valueLabels ? Object.keys(valueLabels).map(Number) : g.v).map((v) => (
        <g key={`v${v}`}>
          <line className="grid-major" x1={0} x2={view.w} y1={toY(view, v)} y2={toY(view, v)} />
          <text className="grid-label" x={4} y={toY(view, v) - 3}>{valueLabels?.[v] ?? Number(v.toFixed(4))}</text>
        </g>
      ))}
      <rect className="after-end" x={end} y={0} width={Math.max(0, view.w - end)} height={view.h} />
      <line className="end-line" x1={end} x2={end} y1={0} y2={view.h} />
      <line className="zero-line" x1={toX(view, 0)} x2={toX(view, 0)} y1={0} y2={view.h} />
    </g>
  );
}

import type { OverlayStore } from '../document/overlay';
import type { GraphStore } from '../document/store';
import type { ArchiveStore } from '../sampler/archiveStore';
import { SamplerPanel } from '../sampler/SamplerPanel';
import { HistoryPanel } from '../history/HistoryPanel';
import type { HistoryStore } from '../history/historyStore';
import { poseAt, rootIndex } from '../sim/poses';
import type { SimClient } from '../sim/SimClient';
import { SIDE_COLORS } from '../viewport/CharacterView';
import { InputsPanel } from './InputsPanel';
import { SequencePanel } from '../sequence/SequencePanel';
import type { EditorSession } from '../document/session';
import { PushTool } from './PushTool';
import { flattenReadouts, formatNumber, type ReadoutValue } from './readouts';
import { useSim } from './useSim';

const hex = (n: number) => `#${n.toString(16).padStart(6, '0')}`;

function Value({ v }: { v: ReadoutValue }) {
  switch (v.kind) {
    case 'number':
      return <>{Number.isInteger(v.value) ? v.value : formatNumber(v.value)}</>;
    case 'vector':
      return (
        <span className="vec">
          {v.value.map((x, i) => (
            <span key={i}>{formatNumber(x)}</span>
          ))}
        </span>
      );
    case 'bool':
      return <span className={`pill ${v.value ? 'on' : ''}`}>{v.value ? 'yes' : 'no'}</span>;
    default:
      return <>{v.value}</>;
  }
}

/** Right-hand panel: the character's state, a repeatable push tool and the sampler. */
export function SidePanel({ client, store, session = null, archives, overlays, history }: { client: SimClient; store: GraphStore; session?: EditorSession | null; archives: ArchiveStore; overlays: OverlayStore; history: HistoryStore }) {
  const s = useSim(client);
  const latest = client.latest;
  const root = s.bodies.length && latest ? poseAt(latest.poses, rootIndex(s.bodies)).position : null;
  const rootName = s.bodies.length ? s.bodies[rootIndex(s.bodies)].name : 'pelvis';
  const lagging = s.lagging;

  return (
    <aside className="side-panel" aria-label="Character">
      <section className="panel-section">
        <h2>Character</h2>
        <dl className="readouts">
          <dt>{rootName}</dt>
          <dd
            aria-label={`${rootName} position`}
            data-testid="root-position"
            data-x={root?.[0]}
            data-y={root?.[1]}
            data-z={root?.[2]}
            className="mono"
          >
            {root ? (
              <span className="vec">
                {root.map((x, i) => (
                  <span key={i}>{formatNumber(x)}</span>
                ))}
              </span>
            ) : (
              '—'
            )}
          </dd>
          <dt>state</dt>
          <dd className={s.status !== 'ready' ? '' : s.fell ? 'bad' : 'good'}>{s.status !== 'ready' ? '—' : s.fell ? 'fell' : 'upright'}</dd>
          <dt>real time</dt>
          <dd className={`mono ${lagging ? 'bad' : ''}`} title={lagging ? 'This machine cannot simulate that fast; frames are dropped.' : undefined}>
            {s.realtime === null ? '—' : `${s.realtime.toFixed(2)}x`}
            {lagging && ` (asked ${s.speed >= 1 ? s.speed : `1/${Math.round(1 / s.speed)}`}x)`}
          </dd>
        </dl>
      </section>

      <SequencePanel client={client} store={store} session={session} />

      <section className="panel-section">
        <h2>Sensors</h2>
        {s.sensors ? (
          <dl className="readouts">
            {flattenReadouts(s.sensors).map((r) => (
              <div className="readout-row" key={r.label}>
                <dt title={r.label}>{r.label}</dt>
                <dd className="mono">
                  <Value v={r.value} />
                </dd>
              </div>
            ))}
          </dl>
        ) : (
          <p className="muted">No sensor data yet.</p>
        )}
      </section>

      <InputsPanel client={client} />

      <PushTool client={client} />

      <HistoryPanel history={history} store={store} client={client} />

      <SamplerPanel client={client} store={store} archives={archives} overlays={overlays} />

      <section className="panel-section legend">
        <h2>Bodies</h2>
        <ul>
          {(['left', 'right', 'center'] as const).map((side) => (
            <li key={side}>
              <span className="swatch" style={{ background: hex(SIDE_COLORS[side]) }} /> {side}
            </li>
          ))}
        </ul>
      </section>
    </aside>
  );
}

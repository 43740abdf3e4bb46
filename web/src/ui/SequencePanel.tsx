/**
 * The document's controllers in sequence (its `sequence` section, docs/graph-format.md):
 * each controller with the template it runs, the running one marked as the core reports it,
 * the blend while one hands over, and the transitions with their conditions. Read-only:
 * the section is data of the document; what it does is the core's.
 */
import type { GraphStore } from '../document/store';
import { useDoc } from '../document/hooks';
import type { SimClient } from '../sim/SimClient';
import { formatNumber } from './readouts';
import { useSim } from './useSim';

interface SequenceSection {
  start?: string;
  controllers?: { name?: string; template?: string }[];
  transitions?: { from?: string; to?: string; when?: string; blend?: number }[];
}

export function SequencePanel({ client, store }: { client: SimClient; store: GraphStore }) {
  const doc = useDoc(store);
  const { controller } = useSim(client);
  const seq = doc.sequence as SequenceSection | undefined;
  if (!seq || !Array.isArray(seq.controllers)) return null;
  return (
    <section className="panel-section sequence" aria-labelledby="sequence-heading">
      <h2 id="sequence-heading">Controllers</h2>
      <ol className="sequence-list" aria-label="Controllers in sequence">
        {seq.controllers.map((c) => {
          const on = controller?.name === c.name;
          const leaving = controller?.from === c.name;
          return (
            <li key={c.name} className={on ? 'on' : leaving ? 'leaving' : undefined} aria-current={on ? 'step' : undefined} data-controller={c.name}>
              <span className="name">{c.name}</span>
              {c.template !== c.name && <span className="muted"> ({c.template})</span>}
              {c.name === seq.start && <span className="muted"> · start</span>}
              {on && controller && (
                <span className="mono" data-testid="controller-time">
                  {' '}
                  {formatNumber(controller.time)} s
                  {controller.from !== undefined && ` · ${Math.round(controller.weight * 100)}% in from ${controller.from}`}
                </span>
              )}
            </li>
          );
        })}
      </ol>
      {(seq.transitions?.length ?? 0) > 0 && (
        <ul className="sequence-transitions" aria-label="Transitions">
          {seq.transitions!.map((t, i) => (
            <li key={i} className="mono">
              {t.from} → {t.to} when {t.when}, blend {t.blend ?? 0.5} s
            </li>
          ))}
        </ul>
      )}
    </section>
  );
}

/**
 * The document's controllers in sequence (its `sequence` section, docs/graph-format.md):
 * each controller with the template it runs, the running one marked as the core reports it,
 * the blend while one hands over, and the transitions, whose condition and blend are edited
 * here (each change one undoable edit of the document, hot-swapped; the core's errors about
 * the section listed as it names them).
 */
import { useStore } from 'zustand';
import type { EditorSession } from '../document/session';
import type { GraphStore } from '../document/store';
import { errorsIn } from '../document/errorsIn';
import { useDoc } from '../document/hooks';
import type { SimClient } from '../sim/SimClient';
import { NumberField, TextField } from '../ui/fields';
import { PlaceErrors } from '../ui/PlaceErrors';
import { formatNumber } from '../ui/readouts';
import { useSim } from '../ui/useSim';
import { DEFAULT_BLEND_S, sequenceOf, setTransitionBlend, setTransitionWhen } from './edits';

export function SequencePanel({ client, store, session }: { client: SimClient; store: GraphStore; session: EditorSession | null }) {
  const doc = useDoc(store);
  const { controller } = useSim(client);
  const seq = sequenceOf(doc);
  if (!seq || !Array.isArray(seq.controllers)) return null;
  const transitions = Array.isArray(seq.transitions) ? seq.transitions : [];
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
      {transitions.length > 0 && (
        <ul className="sequence-transitions" aria-label="Transitions">
          {transitions.map((t, i) => (
            <li key={i} aria-label={`Transition ${i + 1}: ${t.from} to ${t.to}`}>
              <span className="mono">
                {t.from} → {t.to}
              </span>
              <span className="sequence-field">
                when
                <TextField
                  label={`transition ${i + 1} when`}
                  value={typeof t.when === 'string' ? t.when : ''}
                  onChange={(v) => store.apply((d) => setTransitionWhen(d, i, v), `sequence:${i}:when`)}
                />
              </span>
              <span className="sequence-field">
                blend
                <NumberField
                  label={`transition ${i + 1} blend`}
                  value={typeof t.blend === 'number' ? t.blend : DEFAULT_BLEND_S}
                  onChange={(v) => store.apply((d) => setTransitionBlend(d, i, v), `sequence:${i}:blend`)}
                />
                s
              </span>
            </li>
          ))}
        </ul>
      )}
      {session && <SequenceErrors session={session} />}
    </section>
  );
}

/** What the core says is wrong with the section, by place. */
function SequenceErrors({ session }: { session: EditorSession }) {
  return <PlaceErrors issues={errorsIn(useStore(session.state, (s) => s.report), 'sequence')} label="Sequence errors" />;
}

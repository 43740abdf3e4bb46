import type { SimClient } from '../sim/SimClient';
import { useSim } from './useSim';

const TITLES = {
  load: 'The simulation could not start',
  graph: 'The graph was rejected',
  step: 'The simulation blew up',
  intent: 'A command failed',
  crash: 'The simulation stopped and was restarted',
} as const;

const HINTS = {
  load: 'Rebuild the wasm core (npm run build) and reload the page.',
  graph: 'Fix the graph file and load it again.',
  step: 'Your graph is kept. Reset to start again from the initial pose.',
  intent: '',
  crash: 'Your graph is kept as it is. Press Play to run it again.',
} as const;

/** Errors from the worker, the wasm core or the graph, shown in the page. */
export function Alerts({ client }: { client: SimClient }) {
  const { errors } = useSim(client);
  if (!errors.length) return null;
  return (
    <div className="alerts">
      {errors.map((e) => (
        <div key={e.id} className={`alert ${e.stage}`} role="alert">
          <div className="alert-body">
            <strong>{TITLES[e.stage]}</strong>
            <span className="alert-message">{e.message}</span>
            {HINTS[e.stage] && <span className="alert-hint">{HINTS[e.stage]}</span>}
          </div>
          <button type="button" className="alert-close" aria-label="Dismiss" onClick={() => client.dismissError(e.id)}>
            ×
          </button>
        </div>
      ))}
    </div>
  );
}

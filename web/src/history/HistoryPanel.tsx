/**
 * The history panel: the versions (newest first) with what each measurably does, naming,
 * restore, a push test on request, and two picked for the diff view.
 */
import { useState } from 'react';
import { useStore } from 'zustand';
import type { GraphStore } from '../document/store';
import type { SimClient } from '../sim/SimClient';
import type { HistoryStore } from './historyStore';
import { restoreVersion } from './restore';
import { describePush, describeRun, fallStarts, type Version } from './versions';
import './history.css';

const SHOWN = 12;

const clock = (at: number) => new Date(at).toLocaleTimeString([], { hour: '2-digit', minute: '2-digit', second: '2-digit' });

function NameField({ v, history, onDone }: { v: Version; history: HistoryStore; onDone: () => void }) {
  const [text, setText] = useState(v.label ?? '');
  return (
    <form
      className="version-name-form"
      onSubmit={(e) => {
        e.preventDefault();
        void history.rename(v.id, text);
        onDone();
      }}
    >
      <input autoFocus aria-label={`Name of the version saved at ${clock(v.at)}`} value={text} maxLength={80}
        onChange={(e) => setText(e.target.value)} onKeyDown={(e) => e.key === 'Escape' && onDone()} />
      <button type="submit" className="ed-btn">Save name</button>
    </form>
  );
}

function Measures({ v, running, pushing, falls }: { v: Version; running: boolean; pushing: boolean; falls: boolean }) {
  const run = v.run ? (v.run.ok ? describeRun(v.run.value) : `run failed: ${v.run.error}`) : running ? 'measuring a 10 s run…' : 'not measured';
  const push = v.push ? (v.push.ok ? describePush(v.push.value) : `push test failed: ${v.push.error}`) : pushing ? 'push test running…' : null;
  const tip = v.push?.ok ? `quick push test: ${v.push.value.directions} directions × ${v.push.value.phases} phases, ${v.push.value.step_n} N steps, 0.2 s torso pushes` : undefined;
  return (
    <div className="version-measure" data-run={v.run?.ok ? (v.run.value.fell ? 'fell' : 'upright') : v.run ? 'error' : running ? 'running' : 'none'}
      data-distance={v.run?.ok ? v.run.value.distance_m : undefined} data-weakest={v.push?.ok ? v.push.value.weakest_n : undefined}>
      <span className={v.run?.ok && v.run.value.fell ? 'bad' : undefined}>{run}</span>
      {push && <span title={tip}> · {push}</span>}
      {falls && <strong className="fall-mark"> · started to fall here</strong>}
    </div>
  );
}

export function HistoryPanel({ history, store, client }: { history: HistoryStore; store: GraphStore; client: SimClient }) {
  const s = useStore(history.state);
  const [naming, setNaming] = useState<number | null>(null);
  const [all, setAll] = useState(false);
  const falls = fallStarts(s.versions);
  const newestFirst = [...s.versions].reverse();
  const shown = all ? newestFirst : newestFirst.slice(0, SHOWN);
  const newest = newestFirst[0]?.id;
  const canDiff = s.picked.length === 2 || (s.picked.length === 1 && s.picked[0] !== newest);
  return (
    <section className="panel-section history" aria-labelledby="history-title">
      <h2 id="history-title">History</h2>
      <div className="history-actions">
        <button type="button" className="ed-btn" disabled={!canDiff} onClick={() => history.showDiff()}
          title="Compare the two picked versions (one picked: it against the newest) on the canvas">
          Show diff{s.picked.length ? ` (${s.picked.length} picked)` : ''}
        </button>
        {s.diff && <button type="button" className="ed-btn" onClick={() => history.exitDiff()}>Exit diff</button>}
      </div>
      {s.problem && <p className="bad" role="status">{s.problem}</p>}
      {!s.versions.length && <p className="muted">{s.loaded ? 'No versions yet: every autosave point becomes one.' : 'Reading the history…'}</p>}
      <ol className="version-list" aria-label="Versions, newest first">
        {shown.map((v, i) => {
          const picked = s.picked.includes(v.id);
          const title = `${v.label ?? v.graph}${v.restoredFrom !== undefined ? ' (restored)' : ''}`;
          return (
            <li key={v.id} className={`version${picked ? ' picked' : ''}${falls.has(v.id) ? ' falls' : ''}`} data-version={v.id} data-label={v.label ?? ''}
              aria-label={`${i === 0 ? 'Newest version' : 'Version'} saved at ${clock(v.at)}, ${title}`}>
              <div className="version-head">
                <time dateTime={new Date(v.at).toISOString()}>{clock(v.at)}</time>
                <span className={`version-title${v.label ? ' named' : ''}`}>{title}</span>
                {i === 0 && <span className="version-tag">current</span>}
              </div>
              <Measures v={v} running={s.running.includes(history.keyOf(v))} pushing={s.pushing.includes(history.keyOf(v))} falls={falls.has(v.id)} />
              {naming === v.id ? (
                <NameField v={v} history={history} onDone={() => setNaming(null)} />
              ) : (
                <div className="version-actions">
                  <button type="button" className="ed-btn" disabled={i === 0} onClick={() => restoreVersion(history, v.id, store, client)}
                    aria-label={`Restore the version saved at ${clock(v.at)}`}>Restore</button>
                  <button type="button" className="ed-btn" onClick={() => setNaming(v.id)} aria-label={`${v.label ? 'Rename' : 'Name'} the version saved at ${clock(v.at)}`}>
                    {v.label ? 'Rename' : 'Name'}
                  </button>
                  {!v.push?.ok && (
                    <button type="button" className="ed-btn" disabled={s.pushing.includes(history.keyOf(v))} onClick={() => history.requestPush(v.id)}
                      aria-label={`Robustness test of the version saved at ${clock(v.at)}`}
                      title="The push test: the largest 0.2 s torso push survived, per direction (runs in the background)">Robustness</button>
                  )}
                  <label className="version-pick">
                    <input type="checkbox" checked={picked} onChange={() => history.togglePick(v.id)} />
                    Compare<span className="sr-only"> the version saved at {clock(v.at)}</span>
                  </label>
                </div>
              )}
            </li>
          );
        })}
      </ol>
      {newestFirst.length > SHOWN && (
        <button type="button" className="ed-btn" onClick={() => setAll(!all)}>{all ? `Show fewer` : `Show all ${newestFirst.length}`}</button>
      )}
    </section>
  );
}

import type { SimClient } from '../sim/SimClient';
import { useSim } from './useSim';

/** A value as people read it: at most 3 decimals, no trailing zeros. */
const short = (v: number) => String(Number(v.toFixed(3)));

/** Steps across a slider's range: fine enough to steer, coarse enough for the arrow keys. */
const SLIDER_STEPS = 200;

/** The running graph's inputs (its `input` nodes), a slider each within the input's range;
 *  a change reaches the core from the next frame. */
export function InputsPanel({ client }: { client: SimClient }) {
  const { inputs, status } = useSim(client);
  return (
    <section className="panel-section" aria-labelledby="inputs-heading">
      <h2 id="inputs-heading">Inputs</h2>
      {inputs.length === 0 ? (
        <p className="muted">This graph has no inputs (add an input node to steer it from here).</p>
      ) : (
        <dl className="readouts inputs">
          {inputs.map((i) => {
            const id = `graph-input-${i.name}`;
            return (
              <div className="readout-row" key={i.name}>
                <dt>
                  <label htmlFor={id}>{i.name}</label>
                </dt>
                <dd>
                  <input
                    id={id}
                    type="range"
                    min={i.min}
                    max={i.max}
                    step={(i.max - i.min) / SLIDER_STEPS}
                    value={i.value}
                    disabled={status !== 'ready'}
                    aria-valuetext={`${short(i.value)} (from ${short(i.min)} to ${short(i.max)}, default ${short(i.default)})`}
                    onChange={(e) => client.setInput(i.name, Number(e.target.value))}
                  />
                  <output htmlFor={id} className="mono" data-testid={`input-value-${i.name}`}>
                    {short(i.value)}
                  </output>
                </dd>
              </div>
            );
          })}
        </dl>
      )}
    </section>
  );
}

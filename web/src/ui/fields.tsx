/** Small controlled inputs for the inspector: a number keeps what is being typed until it
 *  parses, and follows the document when it changes elsewhere (undo). */
import { useEffect, useState } from 'react';

export function NumberField({ value, onChange, min, max, label, id }: {
  value: number | null;
  onChange: (v: number) => void;
  min?: number;
  max?: number;
  label: string;
  id?: string;
}) {
  const [draft, setDraft] = useState(value === null ? '' : String(value));
  useEffect(() => {
    setDraft((d) => (Number(d) === value && d.trim() !== '' ? d : value === null ? '' : String(value)));
  }, [value]);
  const n = Number(draft);
  const bad = draft.trim() === '' || !Number.isFinite(n) || (min !== undefined && n < min) || (max !== undefined && n > max);
  return (
    <input
      id={id}
      type="number"
      step="any"
      min={min}
      max={max}
      aria-label={label}
      aria-invalid={bad}
      className={bad ? 'invalid' : ''}
      value={draft}
      onChange={(e) => {
        setDraft(e.target.value);
        const v = Number(e.target.value);
        if (e.target.value.trim() !== '' && Number.isFinite(v)) onChange(v);
      }}
    />
  );
}

export function TextField({ value, onChange, label, id, placeholder }: {
  value: string;
  onChange: (v: string) => void;
  label: string;
  id?: string;
  placeholder?: string;
}) {
  return (
    <input id={id} type="text" aria-label={label} placeholder={placeholder} value={value} spellCheck={false}
      onChange={(e) => onChange(e.target.value)} />
  );
}

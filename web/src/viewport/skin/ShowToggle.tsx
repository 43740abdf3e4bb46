/** Mesh / Boxes / Both: what the 3D view draws of a character with a skin. */
import type { ShowMode } from '../CharacterView';

const MODES: { mode: ShowMode; label: string; title: string }[] = [
  { mode: 'mesh', label: 'Mesh', title: 'Draw the skinned mesh only (the boxes can still be pushed)' },
  { mode: 'boxes', label: 'Boxes', title: 'Draw the simulated boxes only' },
  { mode: 'both', label: 'Both', title: 'Draw the mesh and the boxes' },
];

export function ShowToggle({ mode, onChange }: { mode: ShowMode; onChange: (m: ShowMode) => void }) {
  return (
    <span className="view-tool-group" role="group" aria-label="Draw the character as">
      {MODES.map((m) => (
        <button key={m.mode} type="button" className={`view-tool ${mode === m.mode ? 'on' : ''}`} aria-pressed={mode === m.mode} title={m.title}
          onMouseDown={(e) => e.preventDefault()} onClick={() => onChange(m.mode)}>
          {m.label}
        </button>
      ))}
    </span>
  );
}

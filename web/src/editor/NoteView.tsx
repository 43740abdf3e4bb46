/** A note: free text on the canvas, dragged by its top strip, resized from its corners
 *  when selected. Editor-only: the core keeps it and never reads it. */
import { NodeResizer, type NodeProps } from '@xyflow/react';
import { memo, useEffect, useState } from 'react';
import { useEditor } from '../document/context';
import type { NoteFlowNode } from './flowModel';

/** The most characters a note holds (the core's limit, `MAX_NOTE_CHARS`). */
export const NOTE_MAX_CHARS = 10_000;

export const NoteView = memo(function NoteView({ data, selected }: NodeProps<NoteFlowNode>) {
  const { store } = useEditor();
  const { note } = data;
  // typed text shows at once; the document's (undo, another tab's edit) replaces it
  const [text, setText] = useState(note.text);
  useEffect(() => setText(note.text), [note.text]);
  return (
    <div className={`gnote${selected ? ' selected' : ''}`} data-note={note.id}>
      <NodeResizer
        isVisible={selected}
        minWidth={120}
        minHeight={60}
        onResizeEnd={(_e, p) => store.resizeNote(note.id, [p.x, p.y], [p.width, p.height])}
      />
      <div className="note-head" title="Drag to move the note">note</div>
      <textarea
        className="note-text nodrag nowheel nopan"
        aria-label={`Note ${note.id}`}
        placeholder="Write a note…"
        maxLength={NOTE_MAX_CHARS}
        value={text}
        onChange={(e) => {
          setText(e.target.value);
          store.setNoteText(note.id, e.target.value);
        }}
      />
    </div>
  );
});

/** Open… and Save for graph JSON files (the file dialog; dropping a file works anywhere). */
import { useRef } from 'react';
import { useEditor } from '../document/context';
import { download, fileNameFor } from './download';
import { openAnyFile } from './openActions';

export function FileButtons() {
  const env = useEditor();
  const input = useRef<HTMLInputElement>(null);
  return (
    <>
      <input ref={input} type="file" accept=".json,application/json,.bvh,.glb,.gltf" hidden aria-label="Graph file to open"
        onChange={(e) => {
          const f = e.target.files?.[0];
          e.target.value = '';
          if (f) void openAnyFile(env, f);
        }} />
      <button type="button" className="ed-btn" onClick={() => input.current?.click()} title="Open a graph file, or a skeleton (.bvh, .glb, .gltf) to make a character from, or a .bvh clip to simulate (or drop one onto the page)">Open…</button>
      <button type="button" className="ed-btn" title="Save the graph as a JSON file"
        onClick={() => {
          const doc = env.store.getDoc();
          download(fileNameFor(doc.name || env.client.getSnapshot().graphName, 'json'), env.store.serialize());
        }}>
        Save
      </button>
    </>
  );
}

/**
 * "Use in your game": the install line and a three.js snippet with the current document
 * embedded, for the runtime package (@motion-networks/runtime, docs/runtime.md).
 */

export const INSTALL_LINE = 'npm install @motion-networks/runtime three';

/** The graph's display name inside its document text (or a fallback). */
function nameOf(doc: string): string {
  try {
    const n = (JSON.parse(doc) as { name?: unknown }).name;
    return typeof n === 'string' && n.trim() ? n.trim() : 'controller';
  } catch {
    return 'controller';
  }
}

/**
 * A self-contained ES module: the document as a JS object literal (JSON is one), and the
 * few lines that put the live character into a three.js scene.
 */
export function gameSnippet(doc: string): string {
  const name = nameOf(doc).replace(/\*\//g, '* /').replace(/[\r\n]+/g, ' ');
  return `// ${name}: a Motion Networks controller, live in a three.js scene.
//   ${INSTALL_LINE}
import * as THREE from 'three';
import { attachSimulation } from '@motion-networks/runtime/three';

/** The graph document, as the editor saved it. */
export const graph = ${doc.trim()};

/**
 * Adds the simulated character to \`parent\` (a box per body); call update(seconds) every
 * frame. worker: true steps the simulation in a Web Worker.
 */
export function addCharacter(parent = new THREE.Scene()) {
  return attachSimulation(parent, { graph, worker: true });
}

// Example:
//   const character = await addCharacter(scene);
//   const clock = new THREE.Clock();
//   renderer.setAnimationLoop(() => { character.update(clock.getDelta()); renderer.render(scene, camera); });
//   character.push({ body: 'torso', force: [0, 0, 200], duration: 0.2 }); // newtons, seconds
`;
}

/** The download's file stem for a document (its name, file-safe). */
export function snippetStem(doc: string): string {
  return nameOf(doc).replace(/[^A-Za-z0-9._-]+/g, '_').replace(/_+/g, '_').slice(0, 80) || 'controller';
}

import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { FLAT, WorldMeshes, heightfieldGeometry, parseWorld } from './world';

// What Sim.world_json() gives for a world with a turned box and a small heightfield.
const WORLD = JSON.stringify({
  format: 'mnet-world/1',
  name: 'test',
  ground_friction: 0.2,
  boxes: [{ size: [1, 0.1, 2], position: [0, 0.05, 3], rotation: [-0.0873, 0, 0], friction: 0.2 }],
  heightfields: [{ size: [2, 4], position: [0, 0, 8], heights: [[0, 0.1], [0.2, 0.3], [0, 0]], friction: 0.9 }],
});

describe('parseWorld', () => {
  it('reads the boxes and heightfields of the core world', () => {
    const w = parseWorld(WORLD);
    expect(w.name).toBe('test');
    expect(w.groundFriction).toBe(0.2);
    expect(w.boxes).toHaveLength(1);
    expect(w.boxes[0].rotation).toEqual([-0.0873, 0, 0]);
    expect(w.heightfields[0].heights).toHaveLength(3);
  });
  it('draws nothing for what it cannot read', () => {
    expect(parseWorld('')).toBe(FLAT);
    expect(parseWorld('{"boxes": [{"size": [1, 1]}], "heightfields": [{"size": [1, 1], "position": [0, 0, 0], "heights": [[0, 1], [0]]}]}'))
      .toMatchObject({ boxes: [], heightfields: [] });
  });
});

describe('the meshes', () => {
  it('place a box with its XYZ Euler rotation', () => {
    const scene = new THREE.Scene();
    const meshes = new WorldMeshes(scene);
    meshes.set(parseWorld(WORLD));
    const box = meshes.group.children.find((c) => c.name === 'world-box') as THREE.Mesh;
    expect(box.position.toArray()).toEqual([0, 0.05, 3]);
    expect(box.rotation.order).toBe('XYZ');
    expect(box.rotation.x).toBeCloseTo(-0.0873, 6);
    // the turned box's +z end is the higher one, as in the core
    box.updateMatrixWorld();
    const end = new THREE.Vector3(0, 0.05, 1).applyMatrix4(box.matrixWorld);
    expect(end.y).toBeGreaterThan(0.05 + 0.08);
    meshes.set(FLAT);
    expect(meshes.group.children).toHaveLength(0);
  });
  it('lay a heightfield out with rows along z and columns along x', () => {
    const g = heightfieldGeometry(parseWorld(WORLD).heightfields[0]);
    const p = g.getAttribute('position');
    expect(p.count).toBe(6);
    // row 1, column 1: x = +1, z = 0, height 0.3
    expect([p.getX(3), p.getY(3), p.getZ(3)]).toEqual([1, Math.fround(0.3), 0]);
    expect(g.getIndex()?.count).toBe(2 * 2 * 3);
    // the surface faces up
    g.computeVertexNormals();
    expect(g.getAttribute('normal').getY(0)).toBeGreaterThan(0);
  });
});

/**
 * A ghost of the character: the same boxes as the simulated bodies, translucent, casting
 * and taking no shadows, posed from a clip's frames (the tracked clip's kinematic playback)
 * at the simulation's time, so the simulated result can be compared with what it follows.
 */
import * as THREE from 'three';
import type { BodyInfo } from '../sim/protocol';
import { POSE_STRIDE } from '../sim/poses';
import { ghostFrame, ghostFrames } from '../track/ghost';

const GHOST_COLOR = 0x9fe3c8;
const GHOST_OPACITY = 0.3;

export interface GhostInfo {
  bodies: number;
  frames: number;
  frame: number;
  visible: boolean;
}

export class GhostBoxes {
  readonly group = new THREE.Group();
  private meshes: THREE.Mesh<THREE.BoxGeometry, THREE.MeshStandardMaterial>[] = [];
  private poses: Float32Array | null = null;
  private animHz = 0;
  private frames = 0;
  private frame = -1;
  private material = new THREE.MeshStandardMaterial({ color: GHOST_COLOR, transparent: true, opacity: GHOST_OPACITY, depthWrite: false, roughness: 0.8 });
  /** Edges drawn through the solid bodies: where the ghost and the character overlap (the
   *  clip's start, a closely tracked stretch) it still shows. */
  private edges = new THREE.LineBasicMaterial({ color: GHOST_COLOR, transparent: true, opacity: 0.55, depthTest: false });

  constructor() {
    this.group.name = 'ghost';
    this.group.visible = false;
  }

  /** The clip's frames for these bodies, or none (also when they do not fit the bodies). */
  set(bodies: BodyInfo[], poses: Float32Array | null, animHz: number): void {
    this.clear();
    this.frames = poses ? ghostFrames(poses, bodies.length) : 0;
    if (!poses || !this.frames) return;
    this.poses = poses;
    this.animHz = animHz;
    for (const b of bodies) {
      const mesh = new THREE.Mesh(new THREE.BoxGeometry(b.size[0], b.size[1], b.size[2]), this.material);
      mesh.name = `ghost:${b.name}`;
      mesh.castShadow = false;
      mesh.receiveShadow = false;
      mesh.renderOrder = 1; // after the solid bodies, so they show through it
      const edges = new THREE.LineSegments(new THREE.EdgesGeometry(mesh.geometry), this.edges);
      edges.renderOrder = 2;
      mesh.add(edges);
      this.group.add(mesh);
      this.meshes.push(mesh);
    }
    this.group.visible = true;
  }

  /** Poses the boxes at the clip's frame for simulation time `t`; true when it changed. */
  show(t: number): boolean {
    if (!this.poses) return false;
    const f = ghostFrame(t, this.animHz, this.frames);
    if (f === this.frame) return false;
    this.frame = f;
    const o0 = f * this.meshes.length * POSE_STRIDE;
    const p = this.poses;
    this.meshes.forEach((m, i) => {
      const o = o0 + i * POSE_STRIDE;
      m.position.set(p[o], p[o + 1], p[o + 2]);
      m.quaternion.set(p[o + 3], p[o + 4], p[o + 5], p[o + 6]).normalize();
    });
    return true;
  }

  info(): GhostInfo | null {
    return this.poses ? { bodies: this.meshes.length, frames: this.frames, frame: this.frame, visible: this.group.visible } : null;
  }

  dispose(): void {
    this.clear();
    this.material.dispose();
    this.edges.dispose();
  }

  private clear(): void {
    for (const m of this.meshes) {
      m.geometry.dispose();
      m.children.forEach((c) => (c as THREE.LineSegments).geometry.dispose());
    }
    this.group.clear();
    this.meshes = [];
    this.poses = null;
    this.frames = 0;
    this.frame = -1;
    this.group.visible = false;
  }
}

/**
 * The three.js side of the viewport: boxes for the bodies, ground and grid, the world's terrain, soft shadows,
 * a camera that follows the pelvis and orbits with the mouse, hover highlight and
 * mouse-drag pushing with a force arrow. Renders on demand (only when something moved).
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { poseIsFinite, rootIndex, POSE_STRIDE } from '../sim/poses';
import type { BodyInfo, Vec3 } from '../sim/protocol';
import type { LatestFrame } from '../sim/SimClient';
import { headingDelta, headingOf } from '../drive/heading';
import { DEFAULT_SPRING, dragForce, followAlpha, length, rayPlane, type DragSpring } from './drag';
import { viewContext } from './quality';
import { markOnce, STARTUP_MARKS } from '../startup/marks';
import { takeViewContext } from '../startup/early';
import { WorldMeshes, type WorldShape } from './world';
import { WorldGizmo, type BoxPlacement, type GizmoMode } from './worldGizmo';
import type { SkinRig } from './skin/SkinRig';
import { GhostBoxes, type GhostInfo } from './GhostBoxes';

/** What the view draws of the character: the skinned mesh, the simulated boxes, or both. */
export type ShowMode = 'mesh' | 'boxes' | 'both';

export const SIDE_COLORS: Record<BodyInfo['side'], number> = {
  left: 0x3f8cff,
  right: 0xff7043,
  center: 0xc3c8d2,
};
const BACKGROUND = 0x17191d;
const ARROW_COLOR = 0xffc940;
const HOVER_EMISSIVE = 0x2a2f3a;
const GRAB_EMISSIVE = 0x4a3a10;
/** The camera closes half its distance to the pelvis in this many seconds. */
const FOLLOW_HALF_LIFE = 0.25;
/** Chasing (Drive mode): the camera swings half the way behind the heading in this many
 *  seconds (slow enough that the pelvis's yaw sway each step does not shake it). */
const CHASE_HALF_LIFE = 0.6;
const UP = new THREE.Vector3(0, 1, 0);

export interface DragInfo {
  body: string;
  force: Vec3;
  magnitude: number;
}

export interface ViewCallbacks {
  onDrag(body: string, force: Vec3): void;
  onDragEnd(): void;
  /** For the HUD: what is being dragged and how hard, or null. */
  onDragInfo?(info: DragInfo | null): void;
  onHover?(body: string | null): void;
  /** A click (no drag) on the terrain: the index of the world box hit, or null. */
  onWorldClick?(box: number | null): void;
  /** The selected box dragged to a new place with the handles (at the release). */
  onWorldBoxPlaced?(box: number, placement: BoxPlacement): void;
}

/** A press that moves less than this (px) before it is released is a click, not an orbit. */
const CLICK_SLOP_PX = 5;

interface DragState {
  index: number;
  /** Grabbed point in the body's local frame. */
  local: THREE.Vector3;
  /** Drag plane normal (faces the camera at grab time). */
  normal: THREE.Vector3;
  /** Pointer in normalised device coordinates. */
  ndc: THREE.Vector2;
  lastAnchor: THREE.Vector3 | null;
  lastTime: number;
  velocity: THREE.Vector3;
  lastSent: Vec3 | null;
}

const v3 = (v: THREE.Vector3): Vec3 => [v.x, v.y, v.z];

export class CharacterView {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera: THREE.PerspectiveCamera;
  readonly controls: OrbitControls;
  private light: THREE.DirectionalLight;
  private bodyGroup = new THREE.Group();
  private world: WorldMeshes;
  private gizmo: WorldGizmo;
  /** Whether the selected box gets drag handles (only while the world editor is open). */
  private handles = false;
  private meshes: THREE.Mesh<THREE.BoxGeometry, THREE.MeshStandardMaterial>[] = [];
  private bodies: BodyInfo[] = [];
  private root = 0;
  private followTarget = new THREE.Vector3(0, 0.85, 0);
  private chase = false;
  private hasPose = false;
  private lastSeq = -1;
  /** The simulation time of the pose shown (the ghost's clock). */
  private shownTime: number | null = null;
  private hovered = -1;
  private drag: DragState | null = null;
  private arrow: ForceArrow;
  private cursorDot: THREE.Mesh;
  private raycaster = new THREE.Raycaster();
  /** Where a press on empty space (not a body) began, to tell a click from an orbit. */
  private press: { x: number; y: number } | null = null;
  private dirty = true;
  private disposed = false;
  private prototype: THREE.Mesh<THREE.BoxGeometry, THREE.MeshStandardMaterial> | null = null;
  private skin: SkinRig | null = null;
  private show: ShowMode = 'boxes';
  private lastPoses: Float32Array | null = null;
  private ghost = new GhostBoxes();
  private ghostClip: { poses: Float32Array; animHz: number } | null = null;
  spring: DragSpring = DEFAULT_SPRING;

  constructor(
    private container: HTMLElement,
    private cb: ViewCallbacks,
  ) {
    // Throws when WebGL is unavailable; the caller shows that in the page.
    const { quality, canvas, context } = takeViewContext() ?? viewContext();
    this.renderer = new THREE.WebGLRenderer({
      ...(canvas && context ? { canvas, context } : {}),
      antialias: quality.antialias,
      powerPreference: 'high-performance',
    });
    const r = this.renderer;
    r.setPixelRatio(Math.min(window.devicePixelRatio || 1, quality.maxPixelRatio));
    r.shadowMap.enabled = quality.shadows;
    // three r187 removed PCFSoftShadowMap; PCFShadowMap is now the soft, filtered one
    // (its softness is set by light.shadow.radius).
    r.shadowMap.type = THREE.PCFShadowMap;
    r.toneMapping = THREE.ACESFilmicToneMapping;
    r.toneMappingExposure = 1.05;
    r.outputColorSpace = THREE.SRGBColorSpace;
    r.domElement.className = 'viewport-canvas';
    r.domElement.setAttribute('aria-label', '3D view of the character');
    r.domElement.setAttribute('role', 'img');
    r.domElement.dataset.quality = quality.name;
    container.appendChild(r.domElement);

    this.scene.background = new THREE.Color(BACKGROUND);
    this.scene.fog = new THREE.Fog(BACKGROUND, 14, 45);

    this.camera = new THREE.PerspectiveCamera(38, 1, 0.05, 200);
    this.camera.position.set(2.0, 1.45, 2.9);

    this.controls = new OrbitControls(this.camera, r.domElement);
    this.controls.target.copy(this.followTarget);
    this.controls.enableDamping = true;
    this.controls.dampingFactor = 0.12;
    this.controls.minDistance = 0.6;
    this.controls.maxDistance = 25;
    this.controls.maxPolarAngle = Math.PI * 0.495;
    this.controls.addEventListener('change', () => (this.dirty = true));
    this.controls.update();

    // Lights: a cool sky / warm ground fill and a key light that casts soft shadows.
    this.scene.add(new THREE.HemisphereLight(0xdde6ff, 0x2e2a26, 0.85));
    this.light = new THREE.DirectionalLight(0xfff4e8, 3.2);
    this.light.castShadow = true;
    this.light.shadow.mapSize.set(quality.shadowMapSize, quality.shadowMapSize);
    const sc = this.light.shadow.camera;
    sc.left = -3;
    sc.right = 3;
    sc.top = 3;
    sc.bottom = -3;
    sc.near = 0.5;
    sc.far = 25;
    this.light.shadow.bias = -0.0004;
    this.light.shadow.normalBias = 0.015;
    this.light.shadow.radius = quality.shadowRadius;
    this.light.shadow.intensity = 0.8;
    this.scene.add(this.light, this.light.target);
    this.placeLight();

    // Ground with a 1 m grid and a faint 10 cm grid near the origin.
    const ground = new THREE.Mesh(
      new THREE.PlaneGeometry(400, 400),
      new THREE.MeshStandardMaterial({ color: 0x2c3036, roughness: 0.95, metalness: 0 }),
    );
    ground.rotation.x = -Math.PI / 2;
    ground.receiveShadow = true;
    ground.name = 'ground';
    this.scene.add(ground);
    const major = new THREE.GridHelper(60, 60, 0x687080, 0x454b56);
    major.position.y = 0.002;
    const minor = new THREE.GridHelper(10, 100, 0x363a42, 0x363a42);
    minor.position.y = 0.001;
    for (const g of [major, minor]) {
      const m = g.material as THREE.Material;
      m.transparent = true;
      m.opacity = g === major ? 0.8 : 0.5;
      m.depthWrite = false;
      this.scene.add(g);
    }

    this.world = new WorldMeshes(this.scene);
    this.gizmo = new WorldGizmo(this.camera, r.domElement, this.scene, this.controls, (i, p) => this.cb.onWorldBoxPlaced?.(i, p), () => (this.dirty = true));
    this.scene.add(this.bodyGroup, this.ghost.group);

    this.arrow = new ForceArrow(ARROW_COLOR);
    this.arrow.visible = false;
    this.cursorDot = new THREE.Mesh(
      new THREE.SphereGeometry(0.02, 16, 8),
      new THREE.MeshBasicMaterial({ color: ARROW_COLOR, depthTest: false, transparent: true, toneMapped: false }),
    );
    this.cursorDot.renderOrder = 11;
    this.cursorDot.visible = false;
    this.scene.add(this.arrow, this.cursorDot);

    container.addEventListener('pointerdown', this.onPointerDown, { capture: true });
    container.addEventListener('pointermove', this.onPointerMove);
    container.addEventListener('pointerup', this.onPointerUp);
    container.addEventListener('pointercancel', this.onPointerUp);
    container.addEventListener('pointerleave', this.onPointerLeave);
  }

  /** The terrain of the world the character is in (boxes, heightfields). */
  setWorld(world: WorldShape): void {
    this.world.set(world);
    this.attachHandles();
  }

  /** Highlights one world box (the world panel's selection), or none; with `handles`, it
   *  can be dragged (moved, turned or sized as `mode` says). */
  setWorldSelection(box: number | null, handles = false, mode: GizmoMode = 'translate'): void {
    this.world.select(box);
    this.handles = handles;
    this.gizmo.setMode(mode);
    this.attachHandles();
  }

  private attachHandles(): void {
    const i = this.world.selectedIndex;
    this.gizmo.attach(this.handles && i !== null ? this.world.boxMesh(i) : null, i);
    this.dirty = true;
  }

  // ---- bodies ------------------------------------------------------------------------
  setBodies(bodies: BodyInfo[]): void {
    this.endDrag();
    this.setSkin(null); // a skin rides on the bodies it was made for
    this.lastPoses = null;
    for (const m of this.meshes) {
      m.geometry.dispose();
      m.material.dispose();
      m.children.forEach((c) => ((c as THREE.LineSegments).geometry as THREE.BufferGeometry).dispose());
    }
    this.bodyGroup.clear();
    this.meshes = [];
    this.bodies = bodies;
    this.root = rootIndex(bodies);
    this.hovered = -1;
    this.hasPose = false;
    this.lastSeq = -1;
    const edgeMat = edgeMaterial();
    bodies.forEach((b, i) => {
      const mesh = bodyMesh(b, edgeMat);
      mesh.name = b.name;
      mesh.userData.index = i;
      mesh.visible = false; // until the first pose arrives
      this.bodyGroup.add(mesh);
      this.meshes.push(mesh);
    });
    this.ghost.set(bodies, this.ghostClip?.poses ?? null, this.ghostClip?.animHz ?? 0);
    this.applyShow();
    this.dirty = true;
  }

  /** A clip's frames (bodies in this view's order) drawn as a translucent ghost at the
   *  simulation's time, or none. */
  setGhost(clip: { poses: Float32Array; animHz: number } | null): void {
    if (clip === this.ghostClip) return;
    this.ghostClip = clip;
    this.ghost.set(this.bodies, clip?.poses ?? null, clip?.animHz ?? 0);
    const t = this.shownTime;
    if (t !== null) this.ghost.show(t);
    this.dirty = true;
  }

  /** What the ghost draws, for tests. */
  ghostInfo(): GhostInfo | null {
    return this.ghost.info();
  }

  /** The skinned mesh to drive with the bodies (the old one's GPU resources are freed), or none. */
  setSkin(rig: SkinRig | null): void {
    if (rig === this.skin) return;
    this.skin?.dispose();
    this.skin = rig;
    if (rig) {
      this.scene.add(rig.root);
      if (this.lastPoses) rig.drive(this.lastPoses);
    }
    this.applyShow();
  }

  setShow(mode: ShowMode): void {
    this.show = mode;
    this.applyShow();
  }

  /** Hidden boxes keep their place (and can still be grabbed): only their material is off. */
  private applyShow(): void {
    const boxes = !this.skin || this.show !== 'mesh';
    for (const m of this.meshes) {
      m.material.visible = boxes;
      m.children.forEach((c) => (c.visible = boxes));
    }
    if (this.skin) this.skin.root.visible = this.show !== 'boxes';
    this.dirty = true;
  }

  /**
   * Draws a body once, right after the first render, while the core is still loading: a
   * software renderer (SwiftShader) builds a shader program and its pipeline the first
   * time something is drawn with it, a second or more each, so done now, the first pose
   * draws at once. It stands just under the ground below the camera's target: in view (so
   * it is drawn) but hidden by the ground, and a shadow caster below it shades nothing.
   * The prototype is kept: disposing it would release the programs.
   */
  private warmUpBodies(): void {
    if (this.prototype) return;
    this.prototype = bodyMesh({ size: [0.1, 0.1, 0.1], side: 'center' }, edgeMaterial());
    // in the scene itself: its fog and lights are part of the programs
    this.scene.add(this.prototype);
    this.prototype.position.set(this.followTarget.x, -0.2, this.followTarget.z);
    this.renderer.render(this.scene, this.camera);
    this.scene.remove(this.prototype);
  }

  // ---- per displayed frame -----------------------------------------------------------
  /** Applies the latest frame, moves the camera, updates the drag; renders if needed. */
  frame(latest: LatestFrame | null, wallDt: number): void {
    if (this.disposed) return;
    if (latest && latest.seq !== this.lastSeq && latest.poses.length === this.meshes.length * POSE_STRIDE) {
      this.lastSeq = latest.seq;
      this.applyPoses(latest.poses);
      this.updateDrag(latest.time);
      this.shownTime = latest.time;
      this.ghost.show(latest.time);
      this.dirty = true;
    }
    if (this.hasPose && !this.drag) this.follow(wallDt);
    if (this.controls.update()) this.dirty = true;
    if (this.dirty) {
      this.dirty = false;
      this.renderer.render(this.scene, this.camera);
      if (this.hasPose) markOnce(STARTUP_MARKS.firstFrame);
      this.warmUpBodies();
    }
  }

  private applyPoses(p: Float32Array): void {
    for (let i = 0; i < this.meshes.length; i++) {
      const m = this.meshes[i];
      if (!poseIsFinite(p, i)) continue; // a blown-up sim: keep the last good pose
      const o = i * POSE_STRIDE;
      m.position.set(p[o], p[o + 1], p[o + 2]);
      m.quaternion.set(p[o + 3], p[o + 4], p[o + 5], p[o + 6]).normalize();
      m.visible = true;
    }
    if (this.meshes.every((_, i) => poseIsFinite(p, i))) {
      this.lastPoses = p;
      this.skin?.drive(p);
    }
    if (!this.hasPose && this.meshes.length) {
      // first pose: jump the camera to the character instead of gliding from the origin
      const root = this.meshes[this.root];
      const delta = root.position.clone().setY(this.followY(root.position.y)).sub(this.followTarget);
      this.followTarget.add(delta);
      this.controls.target.add(delta);
      this.camera.position.add(delta);
      this.placeLight();
    }
    this.hasPose = true;
  }

  /** Drive mode: besides following the pelvis, the camera swings round behind its heading. */
  setChase(on: boolean): void {
    this.chase = on;
  }

  private followY(y: number): number {
    return THREE.MathUtils.clamp(y - 0.12, 0.3, 1.2);
  }

  private follow(dt: number): void {
    const root = this.meshes[this.root];
    if (!root) return;
    const desired = new THREE.Vector3(root.position.x, this.followY(root.position.y), root.position.z);
    const delta = desired.sub(this.followTarget).multiplyScalar(followAlpha(dt, FOLLOW_HALF_LIFE));
    if (this.chase) this.swingBehind(headingOf(root.quaternion.toArray()), dt);
    if (delta.lengthSq() < 1e-10) return;
    this.followTarget.add(delta);
    this.controls.target.add(delta);
    this.camera.position.add(delta);
    this.placeLight();
    this.dirty = true;
  }

  /** Turns the camera about the followed point towards behind `heading` (rad, left +). */
  private swingBehind(heading: number, dt: number): void {
    const offset = this.camera.position.clone().sub(this.followTarget);
    const behind = heading + Math.PI; // the camera's azimuth atan2(x, z) when it is behind
    const turn = headingDelta(behind, Math.atan2(offset.x, offset.z)) * followAlpha(dt, CHASE_HALF_LIFE);
    if (Math.abs(turn) < 1e-6) return;
    this.camera.position.copy(this.followTarget).add(offset.applyAxisAngle(UP, turn));
    this.dirty = true;
  }

  /** Keeps the key light and its shadow frustum around the character. */
  private placeLight(): void {
    this.light.position.copy(this.followTarget).add(new THREE.Vector3(-3.0, 5.5, 2.5));
    this.light.target.position.copy(this.followTarget);
    this.light.target.updateMatrixWorld();
  }

  resize(width: number, height: number): void {
    if (width <= 0 || height <= 0) return;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.dirty = true;
    this.frame(null, 0);
  }

  // ---- picking -----------------------------------------------------------------------
  private ndcOf(e: PointerEvent, out = new THREE.Vector2()): THREE.Vector2 {
    const rect = this.renderer.domElement.getBoundingClientRect();
    return out.set(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
  }

  private pick(ndc: THREE.Vector2): { index: number; point: THREE.Vector3 } | null {
    this.raycaster.setFromCamera(ndc, this.camera);
    const hit = this.raycaster.intersectObjects(this.meshes.filter((m) => m.visible), false)[0];
    return hit ? { index: hit.object.userData.index as number, point: hit.point.clone() } : null;
  }

  private setHover(i: number): void {
    if (i === this.hovered) return;
    this.hovered = i;
    this.refreshHighlight();
    this.container.style.cursor = i >= 0 ? 'grab' : '';
    this.cb.onHover?.(i >= 0 ? this.bodies[i].name : null);
  }

  private refreshHighlight(): void {
    this.meshes.forEach((m, i) => {
      const e = this.drag?.index === i ? GRAB_EMISSIVE : i === this.hovered ? HOVER_EMISSIVE : 0x000000;
      m.material.emissive.setHex(e);
    });
    this.dirty = true;
  }

  private onPointerDown = (e: PointerEvent): void => {
    if (e.button !== 0 || e.target !== this.renderer.domElement) return;
    if (this.gizmo.engaged) return; // a box's handle: TransformControls has it
    const ndc = this.ndcOf(e);
    const hit = this.pick(ndc);
    this.press = hit ? null : { x: e.clientX, y: e.clientY };
    if (!hit) return; // empty space: let OrbitControls orbit
    e.stopPropagation(); // keep OrbitControls from starting an orbit
    e.preventDefault();
    this.controls.enabled = false;
    const mesh = this.meshes[hit.index];
    this.drag = {
      index: hit.index,
      local: mesh.worldToLocal(hit.point.clone()),
      normal: this.camera.getWorldDirection(new THREE.Vector3()).negate(),
      ndc,
      lastAnchor: null,
      lastTime: 0,
      velocity: new THREE.Vector3(),
      lastSent: null,
    };
    try {
      this.container.setPointerCapture(e.pointerId);
    } catch {
      /* synthetic events have no capturable pointer */
    }
    this.container.style.cursor = 'grabbing';
    this.refreshHighlight();
    this.updateDrag(null);
  };

  private onPointerMove = (e: PointerEvent): void => {
    if (this.drag) {
      this.ndcOf(e, this.drag.ndc);
      this.updateDrag(null);
      return;
    }
    if (e.buttons !== 0) return; // orbiting
    const hit = e.target === this.renderer.domElement ? this.pick(this.ndcOf(e)) : null;
    this.setHover(hit ? hit.index : -1);
  };

  private onPointerUp = (e: PointerEvent): void => {
    const press = this.press;
    this.press = null;
    if (press && e.type === 'pointerup' && Math.hypot(e.clientX - press.x, e.clientY - press.y) < CLICK_SLOP_PX) {
      this.raycaster.setFromCamera(this.ndcOf(e), this.camera);
      this.cb.onWorldClick?.(this.world.boxAt(this.raycaster));
    }
    if (!this.drag) return;
    try {
      this.container.releasePointerCapture(e.pointerId);
    } catch {
      /* not captured */
    }
    this.endDrag();
  };

  private onPointerLeave = (): void => {
    if (!this.drag) this.setHover(-1);
  };

  private endDrag(): void {
    if (!this.drag) return;
    this.drag = null;
    this.controls.enabled = true;
    this.arrow.visible = false;
    this.cursorDot.visible = false;
    this.container.style.cursor = this.hovered >= 0 ? 'grab' : '';
    this.refreshHighlight();
    this.cb.onDragEnd();
    this.cb.onDragInfo?.(null);
  }

  /**
   * Recomputes the drag spring from the grabbed point (moving with its body) to where the
   * pointer ray meets the camera-facing plane through that point, and sends it.
   * `simTime` is given when a new frame arrived (for the anchor velocity).
   */
  private updateDrag(simTime: number | null): void {
    const d = this.drag;
    if (!d) return;
    const mesh = this.meshes[d.index];
    const anchor = mesh.localToWorld(d.local.clone());
    if (simTime !== null) {
      if (d.lastAnchor && simTime > d.lastTime) {
        d.velocity.copy(anchor).sub(d.lastAnchor).divideScalar(simTime - d.lastTime);
      } else if (d.lastAnchor && simTime <= d.lastTime) {
        d.velocity.set(0, 0, 0); // paused or reset
      }
      d.lastAnchor = anchor.clone();
      d.lastTime = simTime;
    }
    this.raycaster.setFromCamera(d.ndc, this.camera);
    const ray = this.raycaster.ray;
    const hit = rayPlane(v3(ray.origin), v3(ray.direction), v3(anchor), v3(d.normal));
    if (!hit) return;
    const cursor = new THREE.Vector3(...hit);
    const force = dragForce(v3(anchor), hit, v3(d.velocity), this.spring);
    const reach = cursor.clone().sub(anchor);
    const len = reach.length();
    this.arrow.visible = len > 0.01;
    if (this.arrow.visible) {
      this.arrow.point(anchor, reach.divideScalar(len), len);
    }
    this.cursorDot.visible = true;
    this.cursorDot.position.copy(cursor);
    this.dirty = true;
    const last = d.lastSent;
    if (!last || Math.abs(last[0] - force[0]) + Math.abs(last[1] - force[1]) + Math.abs(last[2] - force[2]) > 0.25) {
      d.lastSent = force;
      this.cb.onDrag(this.bodies[d.index].name, force);
    }
    this.cb.onDragInfo?.({ body: this.bodies[d.index].name, force, magnitude: length(force) });
  }

  // ---- debug -------------------------------------------------------------------------
  /** Client (CSS pixel) coordinates of a body's centre, for tests and tools. */
  /** `name` is a body, or `world-box:<i>` for the centre of world box i. */
  screenPosition(name: string): { x: number; y: number } | null {
    const box = /^world-box:(\d+)$/.exec(name);
    let at: THREE.Vector3 | null;
    if (box) at = this.world.boxCentre(Number(box[1]));
    else {
      const m = this.meshes.find((mm) => mm.name === name);
      at = m && m.visible ? m.getWorldPosition(new THREE.Vector3()) : null;
    }
    if (!at) return null;
    const p = at.project(this.camera);
    const rect = this.renderer.domElement.getBoundingClientRect();
    return { x: rect.left + ((p.x + 1) / 2) * rect.width, y: rect.top + ((1 - p.y) / 2) * rect.height };
  }

  dispose(): void {
    this.disposed = true;
    const c = this.container;
    c.removeEventListener('pointerdown', this.onPointerDown, { capture: true });
    c.removeEventListener('pointermove', this.onPointerMove);
    c.removeEventListener('pointerup', this.onPointerUp);
    c.removeEventListener('pointercancel', this.onPointerUp);
    c.removeEventListener('pointerleave', this.onPointerLeave);
    this.gizmo.dispose();
    this.controls.dispose();
    this.setSkin(null);
    this.ghost.dispose();
    this.scene.traverse((o) => {
      const mesh = o as THREE.Mesh;
      mesh.geometry?.dispose();
      const mat = mesh.material as THREE.Material | THREE.Material[] | undefined;
      if (Array.isArray(mat)) mat.forEach((m) => m.dispose());
      else mat?.dispose();
    });
    this.prototype?.traverse((o) => {
      const line = o as THREE.Mesh<THREE.BufferGeometry, THREE.Material>;
      line.geometry?.dispose();
      line.material?.dispose();
    });
    this.renderer.dispose();
    this.renderer.domElement.remove();
  }
}

const edgeMaterial = () => new THREE.LineBasicMaterial({ color: 0x0d0f12, transparent: true, opacity: 0.55 });

/** A body's box, lit and shadowed, with its edges drawn. */
function bodyMesh(b: Pick<BodyInfo, 'size' | 'side'>, edgeMat: THREE.LineBasicMaterial) {
  const geo = new THREE.BoxGeometry(b.size[0], b.size[1], b.size[2]);
  const mat = new THREE.MeshStandardMaterial({ color: SIDE_COLORS[b.side], roughness: 0.55, metalness: 0.05 });
  const mesh = new THREE.Mesh(geo, mat);
  mesh.castShadow = true;
  mesh.receiveShadow = true;
  mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(geo), edgeMat));
  return mesh;
}

/** A solid arrow (shaft + head) that reads at any zoom, unlike ArrowHelper's 1 px line. */
class ForceArrow extends THREE.Group {
  private shaft: THREE.Mesh;
  private head: THREE.Mesh;
  private static readonly Y = new THREE.Vector3(0, 1, 0);

  constructor(color: number) {
    super();
    const mat = new THREE.MeshBasicMaterial({ color, depthTest: false, transparent: true, opacity: 0.95, toneMapped: false });
    const shaftGeo = new THREE.CylinderGeometry(1, 1, 1, 12);
    shaftGeo.translate(0, 0.5, 0);
    const headGeo = new THREE.ConeGeometry(1, 1, 16);
    headGeo.translate(0, -0.5, 0);
    this.shaft = new THREE.Mesh(shaftGeo, mat);
    this.head = new THREE.Mesh(headGeo, mat);
    this.shaft.renderOrder = this.head.renderOrder = 10;
    this.add(this.shaft, this.head);
  }

  /** From `origin` along the unit vector `dir` for `len` metres. */
  point(origin: THREE.Vector3, dir: THREE.Vector3, len: number): void {
    this.position.copy(origin);
    this.quaternion.setFromUnitVectors(ForceArrow.Y, dir);
    const headLen = Math.min(0.09, len * 0.4);
    const headRadius = Math.min(0.035, headLen * 0.45);
    const shaftRadius = Math.min(0.009, headRadius * 0.4);
    this.shaft.scale.set(shaftRadius, Math.max(1e-4, len - headLen), shaftRadius);
    this.head.scale.set(headRadius, headLen, headRadius);
    this.head.position.set(0, len, 0);
  }
}

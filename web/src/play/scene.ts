// The game's three.js scene: a lit floor with a grid, a camera that follows a point.
import * as THREE from 'three';

export interface Stage {
  renderer: THREE.WebGLRenderer;
  scene: THREE.Scene;
  camera: THREE.PerspectiveCamera;
  /** Keep the camera at its offset from `target` (smoothly) and draw. */
  render(target: THREE.Vector3): void;
}

const CAMERA_OFFSET = new THREE.Vector3(3.2, 1.6, -2.6); // behind the walker (it walks +z), to its left

export function createStage(canvas: HTMLCanvasElement): Stage {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(devicePixelRatio, 2));
  renderer.shadowMap.enabled = true;
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x20252c);
  scene.fog = new THREE.Fog(0x20252c, 12, 40);
  const camera = new THREE.PerspectiveCamera(50, 1, 0.05, 100);

  scene.add(new THREE.HemisphereLight(0xdfe8ff, 0x30343a, 1.1));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, 8, 2);
  sun.castShadow = true;
  sun.shadow.mapSize.set(1024, 1024);
  scene.add(sun, sun.target);

  const floor = new THREE.Mesh(new THREE.PlaneGeometry(200, 200), new THREE.MeshStandardMaterial({ color: 0x3a4049, roughness: 0.95 }));
  floor.rotation.x = -Math.PI / 2;
  floor.receiveShadow = true;
  scene.add(floor);
  const grid = new THREE.GridHelper(200, 200, 0x596270, 0x4a515c);
  grid.position.y = 0.002;
  scene.add(grid);

  const look = new THREE.Vector3();
  let first = true;
  const resize = () => {
    const w = canvas.clientWidth || innerWidth;
    const h = canvas.clientHeight || innerHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  };
  addEventListener('resize', resize);
  resize();

  return {
    renderer,
    scene,
    camera,
    render(target) {
      const goal = new THREE.Vector3(target.x, 0.9, target.z);
      if (first) look.copy(goal);
      else look.lerp(goal, 0.08);
      first = false;
      camera.position.copy(look).add(CAMERA_OFFSET);
      camera.lookAt(look);
      sun.position.set(look.x + 3, 8, look.z + 2);
      sun.target.position.copy(look);
      renderer.render(scene, camera);
    },
  };
}

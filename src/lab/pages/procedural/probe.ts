import { Mesh, PlaneGeometry, SphereGeometry, type BufferGeometry, type Material, type Scene } from 'three';

// A long plane seen at a grazing angle: near its camera end it is magnified, far away minified.
const PLANE_SIZE = 4;
// The lecture's square, facing the camera and filling most of the view's height.
const SQUARE_SIZE = 2;

type Triple = [number, number, number];
/** Each probe's home viewpoint: the plane at a grazing angle, so one frame holds magnified and minified parts. */
export const HOMES: Record<string, { position: Triple; target: Triple }> = {
  plane: { position: [0, 0.22, 0.35], target: [0, 0, -0.6] },
  square: { position: [0, 0, 2.9], target: [0, 0, 0] },
  sphere: { position: [0, 0.3, 2.4], target: [0, 0, 0] },
};

function geometry(probe: string): BufferGeometry {
  // Plane and square must be PlaneGeometry: their ground truth is derived from the plane's projective map.
  // Many small triangles: float32 perspective interpolation across one huge clipped triangle
  // loses whole periods of uv in the far distance.
  if (probe === 'sphere') return new SphereGeometry(0.75, 160, 96);
  return probe === 'square' ? new PlaneGeometry(SQUARE_SIZE, SQUARE_SIZE, 8, 8) : new PlaneGeometry(PLANE_SIZE, PLANE_SIZE, 64, 64);
}

/** The page's one probe mesh: `show` swaps its geometry and pose. */
export function createProbe(scene: Scene, material: Material) {
  const mesh = new Mesh<BufferGeometry, Material>(geometry('plane'), material);
  scene.add(mesh);
  let shown = '';
  return {
    mesh,
    get name() {
      return shown;
    },
    /** Returns whether the probe changed. */
    show(probe: string): boolean {
      if (probe === shown) return false;
      shown = probe;
      mesh.geometry.dispose();
      mesh.geometry = geometry(probe);
      mesh.rotation.set(probe === 'plane' ? -Math.PI / 2 : 0, 0, 0);
      mesh.position.set(0, 0, probe === 'plane' ? -PLANE_SIZE / 2 + 0.4 : 0);
      return true;
    },
    /** The slow turn of 'spin' (crawling and flicker). */
    spin(timeMs: number): void {
      if (shown === 'plane') mesh.rotation.z = timeMs * 0.00005;
      if (shown === 'sphere') mesh.rotation.y = timeMs * 0.0002;
    },
    dispose: () => mesh.geometry.dispose(),
  };
}
export type Probe = ReturnType<typeof createProbe>;

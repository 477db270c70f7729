// A PatternMaterial's plane, seen square-on (orthographic: uv affine in the pixel) or at a grazing
// angle (perspective), rendered to float targets (linear) and measured per pixel (footprint).
// Shared by the test page (test/browser/page/scenes/patternScenes.ts) and the benchmark page
// (bench/page/scenes/aaMeasure.ts), so both measure the very same view.
import {
  FloatType,
  Matrix4,
  Mesh,
  OrthographicCamera,
  PerspectiveCamera,
  PlaneGeometry,
  RGBAFormat,
  Scene,
  WebGLRenderTarget,
  type Camera,
  type Material,
  type WebGLRenderer,
} from 'three';
import type { PatternOptions } from '../../src/materials/PatternMaterial';
import { planeUvJacobian } from '../../src/reference/aa/planeUv';

/** How the plane is seen. */
export type PlaneView =
  /** Orthographic, square-on; the frame shows uv [u0, u1] × [v0, v1]. */
  | { kind: 'frontal'; u0: number; u1: number; v0: number; v1: number; rotation?: number }
  /** Perspective over a plane lying flat (uv: u along +x, v away from the camera). */
  | { kind: 'grazing'; height: number; pitchDeg: number; yawDeg?: number; fov?: number };

export interface PlaneSceneArgs {
  width: number;
  height: number;
  view: PlaneView;
  /** Sub-pixel camera shift in pixels (setViewOffset), for the flicker figure. */
  shift?: [number, number];
  material: PatternOptions;
}

const PLANE_SIZE = 200;

export interface PlaneScene {
  scene: Scene;
  camera: Camera;
  mesh: Mesh;
  planeSize: [number, number];
}

/** Builds the plane and its camera for a view; the mesh's material is set by the caller. */
export function patternBuildPlane(args: Omit<PlaneSceneArgs, 'material'>): PlaneScene {
  const { width, height, view } = args;
  const scene = new Scene();
  let camera: Camera;
  let mesh: Mesh;
  let planeSize: [number, number];
  if (view.kind === 'frontal') {
    planeSize = [1, 1];
    mesh = new Mesh(new PlaneGeometry(1, 1));
    mesh.rotation.z = view.rotation ?? 0;
    const cam = new OrthographicCamera(view.u0 - 0.5, view.u1 - 0.5, view.v1 - 0.5, view.v0 - 0.5, 0.1, 10);
    cam.position.set(0, 0, 2);
    if (args.shift) cam.setViewOffset(width, height, args.shift[0], args.shift[1], width, height);
    camera = cam;
  } else {
    planeSize = [PLANE_SIZE, PLANE_SIZE];
    // Many triangles: float32 perspective interpolation across a single huge triangle that the
    // near plane clips loses uv precision in the far distance (whole periods at high frequency).
    mesh = new Mesh(new PlaneGeometry(PLANE_SIZE, PLANE_SIZE, 64, 64));
    mesh.rotation.x = -Math.PI / 2;
    mesh.position.set(0, 0, -PLANE_SIZE / 2 + 2);
    const cam = new PerspectiveCamera(view.fov ?? 50, width / height, 0.05, 1000);
    cam.position.set(0, view.height, 0);
    cam.rotation.order = 'YXZ';
    cam.rotation.set((-view.pitchDeg * Math.PI) / 180, ((view.yawDeg ?? 0) * Math.PI) / 180, 0);
    if (args.shift) cam.setViewOffset(width, height, args.shift[0], args.shift[1], width, height);
    camera = cam;
  }
  scene.add(mesh);
  scene.updateMatrixWorld(true);
  camera.updateMatrixWorld(true);
  return { scene, camera, mesh, planeSize };
}

/** inverse(P·V·M), column-major: what planeUv (GLSL and twin) takes. */
export function patternClipToObject(s: PlaneScene): number[] {
  const m = new Matrix4().multiplyMatrices(s.camera.projectionMatrix, s.camera.matrixWorldInverse).multiply(s.mesh.matrixWorld);
  return m.invert().toArray();
}

let target: WebGLRenderTarget | null = null;

/** Renders into a float target and reads the linear RGBA values back (bottom row first). */
export function patternRenderLinear(r: WebGLRenderer, s: PlaneScene, material: Material, width: number, height: number): Float32Array {
  if (!target || target.width !== width || target.height !== height) {
    target?.dispose();
    target = new WebGLRenderTarget(width, height, { type: FloatType, format: RGBAFormat, depthBuffer: true });
  }
  s.mesh.material = material;
  r.setRenderTarget(target);
  r.setClearColor(0x000000, 0);
  r.clear();
  r.render(s.scene, s.camera);
  const out = new Float32Array(width * height * 4);
  r.readRenderTargetPixels(target, 0, 0, width, height, out);
  r.setRenderTarget(null);
  r.setClearColor(0x000000, 1);
  return out;
}

/**
 * Periods per pixel at each pixel (bottom row first): the longer side of the pixel's exact
 * footprint in uv, times the frequency; 0 where the plane does not cover the pixel.
 */
export function patternFootprints(s: PlaneScene, width: number, height: number, frequency: number, covered: Float32Array): Float32Array {
  const m = patternClipToObject(s);
  const out = new Float32Array(width * height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = y * width + x;
      if (covered[i * 4 + 3] < 0.5) continue;
      const [jx, jy] = planeUvJacobian([x + 0.5, y + 0.5], [width, height], m, s.planeSize);
      out[i] = frequency * Math.max(Math.hypot(jx[0], jx[1]), Math.hypot(jy[0], jy[1]));
    }
  }
  return out;
}

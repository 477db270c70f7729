// The texture minification view and float read-back, shared by textureMinification.ts and the
// benchmark pages (bench/page/scenes/textureBench.ts, textureBaked.ts): a plane at a grazing
// angle, rendered into linear float targets. The texture… prefix keeps these names apart from scenes'.
import { FloatType, Mesh, PerspectiveCamera, PlaneGeometry, RGBAFormat, Scene, WebGLRenderer, WebGLRenderTarget, type Material } from 'three';

let shared: WebGLRenderer | null = null;
export function textureBenchRenderer(width: number, height: number): WebGLRenderer {
  if (!shared) {
    const canvas = document.createElement('canvas');
    document.body.appendChild(canvas);
    shared = new WebGLRenderer({ canvas, antialias: false });
  }
  shared.setPixelRatio(1);
  shared.setSize(width, height, false);
  shared.setClearColor(0x000000, 0);
  return shared;
}

/** The plane (24 × 24, uv 0..1 across it) seen from 2 units up, looking 12 units ahead: magnified in front, strongly minified at the back. */
export const PLANE_SIZE = 24;
export function textureGrazingView(material: Material, aspect = 1): { scene: Scene; camera: PerspectiveCamera; mesh: Mesh; dispose(): void } {
  const geometry = new PlaneGeometry(PLANE_SIZE, PLANE_SIZE);
  const mesh = new Mesh(geometry, material);
  mesh.rotation.x = -Math.PI / 2;
  mesh.updateMatrixWorld();
  const scene = new Scene().add(mesh);
  const camera = new PerspectiveCamera(50, aspect, 0.1, 100);
  camera.position.set(0, 2, 11);
  camera.lookAt(0, 0, -2);
  camera.updateMatrixWorld();
  return { scene, camera, mesh, dispose: () => geometry.dispose() };
}

/** Renders into a float target and returns linear RGBA, top row first. */
export function textureRenderLinear(r: WebGLRenderer, scene: Scene, camera: PerspectiveCamera, width: number, height: number): Float32Array {
  const rt = new WebGLRenderTarget(width, height, { type: FloatType, format: RGBAFormat, depthBuffer: true });
  r.setRenderTarget(rt);
  r.clear();
  r.render(scene, camera);
  const raw = new Float32Array(width * height * 4);
  r.readRenderTargetPixels(rt, 0, 0, width, height, raw);
  r.setRenderTarget(null);
  rt.dispose();
  const out = new Float32Array(raw.length);
  const row = width * 4;
  for (let y = 0; y < height; y++) out.set(raw.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  return out;
}

/**
 * The ground truth: the view rendered at `samples` × the resolution in tiles
 * (camera.setViewOffset) and box-averaged back, samples² per pixel, in linear RGB.
 * Alpha is the covered fraction of the pixel.
 */
export function textureSupersampled(r: WebGLRenderer, scene: Scene, camera: PerspectiveCamera, size: number, samples: number): Float32Array {
  const full = size * samples;
  const tile = Math.min(full, 1024);
  const sum = new Float64Array(size * size * 4);
  for (let ty = 0; ty < full; ty += tile) {
    for (let tx = 0; tx < full; tx += tile) {
      // the last tile of a row or column is cut to what is left, so any size × samples works
      const w = Math.min(tile, full - tx);
      const h = Math.min(tile, full - ty);
      camera.setViewOffset(full, full, tx, ty, w, h);
      const px = textureRenderLinear(r, scene, camera, w, h);
      for (let y = 0; y < h; y++) {
        const oy = Math.floor((ty + y) / samples);
        for (let x = 0; x < w; x++) {
          const o = (oy * size + Math.floor((tx + x) / samples)) * 4;
          const k = (y * w + x) * 4;
          sum[o] += px[k];
          sum[o + 1] += px[k + 1];
          sum[o + 2] += px[k + 2];
          sum[o + 3] += px[k + 3];
        }
      }
    }
  }
  camera.clearViewOffset();
  const n = samples * samples;
  return Float32Array.from(sum, (v) => v / n);
}

/** RMSE in linear RGB over the pixels the plane covers fully in the truth and in the image. */
export function textureRmseCovered(image: Float32Array, truth: Float32Array): number {
  let s = 0;
  let n = 0;
  for (let i = 0; i < truth.length; i += 4) {
    if (truth[i + 3] < 0.999 || image[i + 3] < 0.5) continue;
    for (let c = 0; c < 3; c++) {
      const d = image[i + c] - truth[i + c];
      s += d * d;
    }
    n += 3;
  }
  return Math.sqrt(s / n);
}

/** RMSE against `truth` of each mode's material on the grazing view (see textureRmseCovered). */
export function textureModeErrors(r: WebGLRenderer, size: number, truth: Float32Array, modes: readonly string[], materialOf: (mode: string) => Material): Record<string, number> {
  const out: Record<string, number> = {};
  for (const mode of modes) {
    const material = materialOf(mode);
    const view = textureGrazingView(material);
    out[mode] = textureRmseCovered(textureRenderLinear(r, view.scene, view.camera, size, size), truth);
    view.dispose();
    material.dispose();
  }
  return out;
}

/** ms per frame: each frame ends in a 1-pixel readPixels, so the GPU's work is included. */
export function textureTimeFrames(r: WebGLRenderer, scene: Scene, camera: PerspectiveCamera, frames: number): number[] {
  const gl = r.getContext();
  const pixel = new Uint8Array(4);
  const frame = () => {
    r.render(scene, camera);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  };
  for (let i = 0; i < 3; i++) frame();
  const times: number[] = [];
  for (let i = 0; i < frames; i++) {
    const t0 = performance.now();
    frame();
    times.push(performance.now() - t0);
  }
  return times;
}

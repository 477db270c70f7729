import { WebGLRenderer, type Camera, type Object3D } from 'three';

export interface EncodedPixels {
  width: number;
  height: number;
  base64: string;
}

let shared: WebGLRenderer | null = null;

/** One renderer for the page (program cache included), resized per call. No MSAA: pixels must be exact. */
export function renderer(width: number, height: number): WebGLRenderer {
  if (!shared) {
    const canvas = document.createElement('canvas');
    document.body.appendChild(canvas);
    shared = new WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true, alpha: false });
    if (!shared.getContext() || !(shared.getContext() instanceof WebGL2RenderingContext)) throw new Error('no WebGL2 context');
  }
  shared.setPixelRatio(1);
  shared.setSize(width, height, false);
  shared.setClearColor(0x000000, 1);
  return shared;
}

export function toBase64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

/** Renders to the canvas and reads the framebuffer back, top row first. */
export function renderPixels(r: WebGLRenderer, scene: Object3D, camera: Camera): EncodedPixels {
  r.render(scene, camera);
  return readCanvas(r);
}

export function readCanvas(r: WebGLRenderer): EncodedPixels {
  const gl = r.getContext();
  const width = gl.drawingBufferWidth;
  const height = gl.drawingBufferHeight;
  const raw = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, raw);
  const flipped = new Uint8Array(raw.length);
  const row = width * 4;
  for (let y = 0; y < height; y++) flipped.set(raw.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  return { width, height, base64: toBase64(flipped) };
}

// A WebGPURenderer's canvas as RGBA bytes, top row first on both backends (a 2D canvas copy).
// Read in the same task as render(): a WebGPU canvas read later gives zeros (its texture is gone once presented).
import type { Camera, Object3D } from 'three';
import type { WebGPURenderer } from 'three/webgpu';
import { toBase64, type EncodedPixels } from '../../../tools/page/gl';

export function renderCanvas(r: WebGPURenderer, scene: Object3D, camera: Camera): EncodedPixels {
  r.render(scene, camera);
  const source = r.domElement;
  const copy = document.createElement('canvas');
  copy.width = source.width;
  copy.height = source.height;
  const ctx = copy.getContext('2d', { willReadFrequently: true })!;
  ctx.drawImage(source, 0, 0);
  const { data } = ctx.getImageData(0, 0, copy.width, copy.height);
  return { width: copy.width, height: copy.height, base64: toBase64(new Uint8Array(data.buffer)) };
}

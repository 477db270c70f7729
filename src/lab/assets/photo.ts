import { DataTexture, FloatType, LinearFilter, LinearMipmapLinearFilter, RepeatWrapping, RGBAFormat, SRGBColorSpace, UnsignedByteType } from 'three';
import { linearToSRGB } from '../../reference';

/**
 * Natural photographs for the lab's texture demos (and the tests and benchmarks that
 * reproduce them): Poly Haven panoramas (CC0 1.0, public domain) as shipped, 512×256,
 * inside the npm package @pmndrs/assets (CC0-1.0, a devDependency: this is a lab asset,
 * not part of the library). They are bundled as data URIs, so nothing is downloaded at
 * run time.
 */
export const PHOTOS = {
  forest: { title: 'Forest (Poly Haven, CC0)', load: () => import('@pmndrs/assets/hdri/forest.exr.js') },
  venice: { title: 'Venice sunset (Poly Haven, CC0)', load: () => import('@pmndrs/assets/hdri/venice.exr.js') },
  city: { title: 'City (Poly Haven, CC0)', load: () => import('@pmndrs/assets/hdri/city.exr.js') },
} as const;
export type PhotoName = keyof typeof PHOTOS;
export const PHOTO_LICENSE = 'CC0 1.0 (Poly Haven HDRIs, via the npm package @pmndrs/assets, CC0-1.0)';

/**
 * Turns HDR linear RGB(A) floats into sRGB-encoded RGBA8: exposure set so the
 * log-average luminance lands on mid grey (0.18), then 1 − e^(−x) per channel, which
 * keeps shadows linear and rolls bright sky off instead of clipping it.
 */
export function tonemapToSRGB8(data: ArrayLike<number>, width: number, height: number, channels: number): Uint8Array {
  const n = width * height;
  let logSum = 0;
  for (let p = 0; p < n; p++) {
    const k = p * channels;
    const y = 0.2126 * data[k] + 0.7152 * data[k + 1] + 0.0722 * data[k + 2];
    logSum += Math.log(1e-4 + Math.max(y, 0));
  }
  const exposure = 0.18 / Math.exp(logSum / n);
  const out = new Uint8Array(n * 4);
  for (let p = 0; p < n; p++) {
    for (let c = 0; c < 3; c++) {
      const x = 1 - Math.exp(-Math.max(data[p * channels + c], 0) * exposure * 1.6);
      out[p * 4 + c] = Math.round(linearToSRGB(x) * 255);
    }
    out[p * 4 + 3] = 255;
  }
  return out;
}

/**
 * One of PHOTOS as an sRGB, mip-mapped (GPU-generated), repeat-wrapped texture,
 * oriented as a photo should be on a plane's uv (row 0 at v = 0).
 */
export async function loadPhoto(name: PhotoName = 'forest'): Promise<DataTexture> {
  const spec = PHOTOS[name];
  if (!spec) throw new Error(`loadPhoto: unknown photo "${String(name)}"; known: ${Object.keys(PHOTOS).join(', ')}`);
  const uri = (await spec.load()).default;
  const buffer = await (await fetch(uri)).arrayBuffer();
  // Loaded on first use: code that never asks for a photo never pulls in the EXR decoder.
  const { EXRLoader } = await import('three/examples/jsm/loaders/EXRLoader.js');
  const exr = new EXRLoader().setDataType(FloatType).parse(buffer);
  const { data, width, height } = exr as { data: Float32Array; width: number; height: number };
  const channels = data.length / (width * height);
  const tex = new DataTexture(tonemapToSRGB8(data, width, height, channels), width, height, RGBAFormat, UnsignedByteType);
  tex.colorSpace = SRGBColorSpace;
  tex.wrapS = tex.wrapT = RepeatWrapping;
  tex.magFilter = LinearFilter;
  tex.minFilter = LinearMipmapLinearFilter;
  tex.generateMipmaps = true;
  tex.name = spec.title;
  tex.needsUpdate = true;
  return tex;
}

// slSampleBias / slSampleLevel / slSampleGrad on the coloured mip chain (every level one flat
// colour, src/textures/mipColors.ts), trilinear: the colour read tells which levels were blended
// and by how much. uv = screen position × scale, so its derivatives are exactly the scale.
import { FloatType, LinearMipmapLinearFilter, NearestFilter, RGBAFormat, DataTexture, type Node } from 'three/webgpu';
import { float, ivec2, screenCoordinate, textureLoad, vec2, vec4 } from 'three/tsl';
import { slSampleBias, slSampleGrad, slSampleLevel } from '../../../../src/tsl/texture/index';
import { mipColorTexture } from '../../../../src/textures/mipColors';
import { toBase64 } from '../../../../tools/page/gl';
import { rendererFor, type Backend } from '../renderers';
import { renderToFloat } from './tslGrid';

const SAMPLERS = { slSampleBias, slSampleLevel, slSampleGrad };

export interface SampleArgs {
  backend: Backend;
  fn: keyof typeof SAMPLERS;
  width: number;
  height: number;
  /** uv per pixel, across and down. */
  scale: [number, number];
  /** Size of the mip chain's level 0. */
  size: number;
  /** The per-pixel bias, level or gradScale, top row first. */
  values: number[];
}

/** The colours read (linear RGB, float32, 4 per pixel, top row first). */
export async function tslSample(args: SampleArgs): Promise<{ base64: string }> {
  const { width, height } = args;
  const map = mipColorTexture(args.size);
  map.minFilter = LinearMipmapLinearFilter;
  const data = new Float32Array(width * height * 4);
  args.values.forEach((v, i) => (data[i * 4] = v));
  const perPixel = new DataTexture(data, width, height, RGBAFormat, FloatType);
  perPixel.minFilter = perPixel.magFilter = NearestFilter;
  perPixel.needsUpdate = true;
  const value = textureLoad(perPixel, ivec2(screenCoordinate.xy)).x as unknown as Node<'float'>;
  const uv = screenCoordinate.mul(vec2(...args.scale));
  const colour = vec4(SAMPLERS[args.fn](map, uv, value).rgb, float(1));
  const out = await renderToFloat(await rendererFor(args.backend), colour, width, height);
  map.dispose();
  perPixel.dispose();
  return { base64: toBase64(new Uint8Array(out.buffer)) };
}

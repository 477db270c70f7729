// Evaluates one of our TSL functions for a grid of inputs, one case per pixel, into a float
// render target, on WebGPURenderer's WebGL2 or native WebGPU backend; the test compares the
// values with the function's TypeScript twin.
import { DataTexture, FloatType, Matrix4, NearestFilter, NodeMaterial, NoBlending, QuadMesh, RenderTarget, RGBAFormat, type Node, type WebGPURenderer } from 'three/webgpu';
import { float, int, ivec2, screenCoordinate, textureLoad, uniform, vec2, vec3, vec4 } from 'three/tsl';
import * as aa from '../../../../src/tsl/aa/index';
import * as pattern from '../../../../src/tsl/pattern/index';
import * as tex from '../../../../src/tsl/texture/index';
import { toBase64 } from '../../../../tools/page/gl';
import { readsBottomUp, rendererFor, type Backend } from '../renderers';
import { scalarsOf, SIGNATURES } from '../signatures';

const FUNCTIONS = { ...aa, ...pattern, ...tex } as unknown as Record<string, (...args: Node[]) => Node>;

export interface GridArgs {
  backend: Backend;
  fn: string;
  width: number;
  height: number;
  /** Float32 scalars, case after case (top row first), base64. */
  inputs: string;
  /** The one matrix of a mat4 parameter, column-major (three's elements). */
  matrix?: number[];
}

const fromBase64 = (s: string): Float32Array => {
  const bytes = Uint8Array.from(atob(s), (c) => c.charCodeAt(0));
  return new Float32Array(bytes.buffer);
};

// The inputs as RGBA float textures, 4 scalars per texel, read with textureLoad at the pixel.
function inputScalars(values: Float32Array, perCase: number, width: number, height: number): { scalar: (i: number) => Node<'float'>; textures: DataTexture[] } {
  const count = Math.ceil(perCase / 4);
  const textures: DataTexture[] = [];
  for (let t = 0; t < count; t++) {
    const data = new Float32Array(width * height * 4);
    for (let p = 0; p < width * height; p++) for (let c = 0; c < 4 && 4 * t + c < perCase; c++) data[p * 4 + c] = values[p * perCase + 4 * t + c];
    const texture = new DataTexture(data, width, height, RGBAFormat, FloatType);
    texture.minFilter = texture.magFilter = NearestFilter;
    texture.needsUpdate = true;
    textures.push(texture);
  }
  const at = ivec2(screenCoordinate.xy); // top row first on both backends (three flips WebGL's)
  const loads = textures.map((t) => textureLoad(t, at).toVar());
  const channel = ['x', 'y', 'z', 'w'] as const;
  return { scalar: (i) => loads[i >> 2][channel[i & 3]] as unknown as Node<'float'>, textures };
}

/** The function's values for every case: float32, 4 per case (unused channels 0), top row first. */
export async function tslEvaluate(args: GridArgs): Promise<{ base64: string; native: boolean }> {
  const sig = SIGNATURES[args.fn];
  const fn = FUNCTIONS[args.fn];
  if (!sig || !fn) throw new Error(`no TSL function ${args.fn}`);
  const { width, height } = args;
  const perCase = sig.inputs.reduce((n, t) => n + scalarsOf(t), 0);
  const { scalar, textures } = inputScalars(fromBase64(args.inputs), perCase, width, height);
  let next = 0;
  const take = () => scalar(next++);
  const params = sig.inputs.map((t): Node => {
    if (t === 'float') return take();
    if (t === 'int') return int(take());
    if (t === 'vec2') return vec2(take(), take());
    if (t === 'vec3') return vec3(take(), take(), take());
    return uniform(new Matrix4().fromArray(args.matrix ?? []));
  });
  const value = fn(...params);
  const out =
    sig.output === 'float' ? vec4(value as Node<'float'>, 0, 0, 1) : sig.output === 'vec2' ? vec4(value as Node<'vec2'>, 0, 1) : vec4(value as Node<'vec3'>, float(1));
  const renderer = await rendererFor(args.backend);
  const data = await renderToFloat(renderer, out, width, height);
  for (const t of textures) t.dispose();
  return { base64: toBase64(new Uint8Array(data.buffer)), native: !readsBottomUp(renderer) };
}

/** Draws `colour` over a width × height RGBA32F target and reads it back top row first. */
export async function renderToFloat(renderer: WebGPURenderer, colour: Node, width: number, height: number): Promise<Float32Array> {
  const material = new NodeMaterial();
  material.fragmentNode = colour;
  material.blending = NoBlending;
  material.depthTest = material.depthWrite = false;
  const target = new RenderTarget(width, height, { type: FloatType, format: RGBAFormat, depthBuffer: false });
  const quad = new QuadMesh(material);
  renderer.setRenderTarget(target);
  quad.render(renderer);
  renderer.setRenderTarget(null);
  const raw = (await renderer.readRenderTargetPixelsAsync(target, 0, 0, width, height)) as Float32Array;
  target.dispose();
  material.dispose();
  if (!readsBottomUp(renderer)) return new Float32Array(raw);
  const flipped = new Float32Array(raw.length);
  const row = width * 4;
  for (let y = 0; y < height; y++) flipped.set(raw.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  return flipped;
}

// TSL siblings of src/glsl/texture/sampleBias.glsl, sampleLevel.glsl and sampleGrad.glsl; twins
// sampleBias, sampleLevel, sampleGrad in src/reference/texture/sampleLevel.ts.
// Plain functions, not layout Fns: a sampled texture is a node of its own in TSL, not a
// function argument, so each returns the texture node configured for that call.
import { float, texture } from 'three/tsl';
import { dFdxFine, dFdyFine } from '../aa/fineDerivatives';
import type { Node, Texture, TextureNode } from 'three/webgpu';

type Map = Texture | TextureNode;
type Scalar = Node<'float'> | number;
const node = (x: Scalar): Node<'float'> => (typeof x === 'number' ? float(x) : x);

/** slSampleBias: the hardware's level (from the derivatives of uv) plus bias. Fragment stage only. */
export const slSampleBias = (map: Map, uv: Node<'vec2'>, bias: Scalar): TextureNode => texture(map, uv).bias(node(bias));

/** slSampleLevel: the level given, not estimated; works in the vertex stage too. */
export const slSampleLevel = (map: Map, uv: Node<'vec2'>, level: Scalar): TextureNode => texture(map, uv).level(node(level));

/** slSampleGrad: the derivatives of uv (per pixel: dFdxFine) scaled by gradScale, the anisotropic footprint with them. Fragment stage only. */
export const slSampleGrad = (map: Map, uv: Node<'vec2'>, gradScale: Scalar): TextureNode => texture(map, uv).grad(dFdxFine(uv).mul(gradScale), dFdyFine(uv).mul(gradScale));

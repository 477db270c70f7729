// The TSL lighting functions (src/tsl/lighting) on the GPU for a list of inputs: case i's inputs
// are texels of float textures (one texture per input slot), its output is written into a float
// target with i itself in alpha, so the Node side maps results back whatever the backend's
// row order.
import { DataTexture, FloatType, NearestFilter, RGBAFormat, type Scene } from 'three';
import { MeshBasicNodeMaterial, QuadMesh, RenderTarget, type Node, type TextureNode } from 'three/webgpu';
import { Fn, float, int, ivec2, mat3, mat4, screenCoordinate, texture, textureLoad, vec3, vec4 } from 'three/tsl';
import * as sl from '../../../../src/tsl';
import { gpuRenderer, type Backend } from '../gpu';

type V3 = Node<'vec3'>;
type F = Node<'float'>;
type Kind = 'float' | 'vec3' | 'vec4' | 'mat3' | 'mat4' | 'int';
/** A case's own lights in the light texture: the texture, and the case's first light. */
interface LightData {
  data: TextureNode;
  base: Node<'int'>;
}
interface Case {
  args: Kind[];
  out: (a: Node[], lights: LightData) => Node;
}

const classic = (specularModel: 'blinn' | 'phong', twoSided = false) => ({ specularModel, twoSided });
function lightSums(a: Node[], o: sl.SlPhongOptions) {
  const sums = { diffuse: vec3(0).toVar(), specular: vec3(0).toVar() };
  sl.slPhongLight(sums, a[0] as V3, a[1] as V3, a[2] as V3, a[3] as V3, a[4] as F, o);
  return sums;
}
function packedSums(a: Node[], o: sl.SlPhongOptions) {
  const sums = { diffuse: vec3(0).toVar(), specular: vec3(0).toVar() };
  const v4 = (k: number) => a[k] as Node<'vec4'>;
  sl.slPhongPackedLight(sums, v4(0), v4(1), v4(2), 1, a[3] as V3, a[4] as V3, a[5] as V3, a[6] as F, o);
  return sums;
}
const PHONG_LIGHT: Kind[] = ['vec3', 'vec3', 'vec3', 'vec3', 'float'];
// position, colorCutoff, spot, then p, n, e, shininess
const PACKED: Kind[] = ['vec4', 'vec4', 'vec4', 'vec3', 'vec3', 'vec3', 'float'];
function shapedSums(shape: number, a: Node[], o: sl.SlPhongOptions) {
  const sums = { diffuse: vec3(0).toVar(), specular: vec3(0).toVar() };
  const v4 = (k: number) => a[k] as Node<'vec4'>;
  sl.slPhongShapedLight(sums, shape, v4(0), v4(1), v4(2), 1, a[3] as V3, a[4] as V3, a[5] as V3, a[6] as F, o);
  return sums;
}
/** slPhongShapedLight for every shape lightShape may give (kind 3 is none), as 'slPhongShapedLight:<shape>.<part>'. */
const SHAPED: Record<string, Case> = {};
for (let shape = 0; shape < 32; shape++) {
  if ((shape & 3) === 3) continue;
  for (const part of ['diffuse', 'specular'] as const) SHAPED[`slPhongShapedLight:${shape}.${part}`] = { args: PACKED, out: (a) => shapedSums(shape, a, classic('blinn'))[part] };
}

// light i of the case (an int input), then p, n, e, shininess
const SLOT: Kind[] = ['int', 'vec3', 'vec3', 'vec3', 'float'];
function slotSums(a: Node[], d: LightData, o: sl.SlPhongOptions) {
  const sums = { diffuse: vec3(0).toVar(), specular: vec3(0).toVar() };
  sl.slPhongLightSlot(sums, d.data, d.base.add(a[0] as Node<'int'>), a[1] as V3, a[2] as V3, a[3] as V3, a[4] as F, o);
  return sums;
}
// the count, base ambient, the gradient's columns, then p, n, e, shininess
const SCENE: Kind[] = ['int', 'vec3', 'mat3', 'vec3', 'vec3', 'vec3', 'float'];
function sceneSums(a: Node[], d: LightData, o: sl.SlPhongOptions) {
  const lights = { ambient: a[1] as V3, gradient: a[2] as Node<'mat3'>, data: d.data, count: a[0] as Node<'int'>, first: d.base };
  return sl.slPhongSceneLights(lights, a[3] as V3, a[4] as V3, a[5] as V3, a[6] as F, o);
}

/** Each function by the name the test asks for; variants chosen at build time carry a suffix. */
export const TSL_LIGHTING_CASES: Record<string, Case> = {
  slLambert: { args: ['vec3', 'vec3'], out: (a) => sl.slLambert(a[0] as V3, a[1] as V3) },
  slPhongSpecular: { args: ['vec3', 'vec3', 'vec3', 'float'], out: (a) => sl.slPhongSpecular(a[0] as V3, a[1] as V3, a[2] as V3, a[3] as F) },
  slBlinnSpecular: { args: ['vec3', 'vec3', 'vec3', 'float'], out: (a) => sl.slBlinnSpecular(a[0] as V3, a[1] as V3, a[2] as V3, a[3] as F) },
  'slSpecularTerm:phong': { args: ['vec3', 'vec3', 'vec3', 'float'], out: (a) => sl.slSpecularTerm(a[0] as V3, a[1] as V3, a[2] as V3, a[3] as F, 'phong') },
  'slSpecularTerm:blinn': { args: ['vec3', 'vec3', 'vec3', 'float'], out: (a) => sl.slSpecularTerm(a[0] as V3, a[1] as V3, a[2] as V3, a[3] as F, 'blinn') },
  slDistanceAttenuation: { args: ['float', 'float', 'float'], out: (a) => sl.slDistanceAttenuation(a[0] as F, a[1] as F, a[2] as F) },
  slSpotAttenuation: { args: ['float', 'float', 'float'], out: (a) => sl.slSpotAttenuation(a[0] as F, a[1] as F, a[2] as F) },
  slHemisphereAmbient: { args: ['vec3', 'vec3', 'mat3'], out: (a) => sl.slHemisphereAmbient(a[0] as V3, a[1] as V3, a[2] as Node<'mat3'>) },
  slProbeIrradiance: { args: ['vec3', 'vec3', 'vec3', 'vec3', 'vec3', 'vec3', 'vec3'], out: (a) => sl.slProbeIrradiance(...(a as [V3, V3, V3, V3, V3, V3, V3])) },
  'slEyeVectorView:perspective': { args: ['vec3'], out: (a) => sl.slEyeVectorView(a[0] as V3, false) },
  'slEyeVectorWorld:perspective': { args: ['vec3', 'vec3'], out: (a) => sl.slEyeVectorWorld(a[0] as V3, a[1] as V3, mat4(), false) },
  'slDiffuseBrdf:three': { args: ['vec3'], out: (a) => sl.slDiffuseBrdf(a[0] as V3, 'three') },
  'slSpecularBrdf:classic': { args: ['vec3', 'vec3'], out: (a) => sl.slSpecularBrdf(a[0] as V3, a[1] as V3, 'classic') },
  'slPhongLight:blinn.diffuse': { args: PHONG_LIGHT, out: (a) => lightSums(a, classic('blinn')).diffuse },
  'slPhongLight:blinn.specular': { args: PHONG_LIGHT, out: (a) => lightSums(a, classic('blinn')).specular },
  'slPhongLight:phong.specular': { args: PHONG_LIGHT, out: (a) => lightSums(a, classic('phong')).specular },
  'slPhongLight:phongTwoSided.diffuse': { args: PHONG_LIGHT, out: (a) => lightSums(a, classic('phong', true)).diffuse },
  'slPhongLight:phongTwoSided.specular': { args: PHONG_LIGHT, out: (a) => lightSums(a, classic('phong', true)).specular },
  'slPhongPackedLight:blinn.diffuse': { args: PACKED, out: (a) => packedSums(a, classic('blinn')).diffuse },
  'slPhongPackedLight:blinn.specular': { args: PACKED, out: (a) => packedSums(a, classic('blinn')).specular },
  slCutoffWindow: { args: ['float'], out: (a) => sl.slCutoffWindow(a[0] as F) },
  slSRGBTransferOETF: { args: ['vec4'], out: (a) => sl.slSRGBTransferOETF(a[0] as Node<'vec4'>) },
  'slPhongLightSlot:blinn.diffuse': { args: SLOT, out: (a, d) => slotSums(a, d, classic('blinn')).diffuse },
  'slPhongLightSlot:phong.specular': { args: SLOT, out: (a, d) => slotSums(a, d, classic('phong')).specular },
  'slPhongSceneLights:blinn.ambient': { args: SCENE, out: (a, d) => sceneSums(a, d, classic('blinn')).ambient },
  'slPhongSceneLights:blinn.diffuse': { args: SCENE, out: (a, d) => sceneSums(a, d, classic('blinn')).diffuse },
  'slPhongSceneLights:blinn.specular': { args: SCENE, out: (a, d) => sceneSums(a, d, classic('blinn')).specular },
  // the cluster's integers as floats
  'slClusterIndex:perspective': { args: ['vec3', 'mat4', 'vec4', 'vec4'], out: (a) => vec3(sl.slClusterIndex(a[0] as V3, a[1] as Node<'mat4'>, a[2] as Node<'vec4'>, (a[3] as Node<'vec4'>).xy)) },
  'slClusterIndex:orthographic': { args: ['vec3', 'mat4', 'vec4', 'vec4'], out: (a) => vec3(sl.slClusterIndex(a[0] as V3, a[1] as Node<'mat4'>, a[2] as Node<'vec4'>, (a[3] as Node<'vec4'>).xy)) },
  ...SHAPED,
};

const SLOTS: Record<Kind, number> = { float: 1, int: 1, vec3: 1, vec4: 1, mat3: 3, mat4: 4 };
const WIDTH = 64;

/**
 * Evaluates case `name` for `count` inputs. `slots[k]` holds input slot k's texels (4 floats a
 * case); a float input reads x, a vec3 xyz, a vec4 the texel, a mat3 three slots of columns. Returns the outputs as 4 floats a case (xyz the result, w unused), the backend and,
 * with `shader`, the generated fragment shader.
 */
export async function evalTslLighting(args: { backend: Backend; name: string; count: number; slots: number[][]; shader?: boolean; data?: number[]; lightsPerCase?: number }) {
  const c = TSL_LIGHTING_CASES[args.name];
  if (!c) throw new Error(`no TSL case ${args.name}`);
  const height = Math.ceil(args.count / WIDTH);
  const textures = args.slots.map((values) => {
    const data = new Float32Array(WIDTH * height * 4);
    data.set(values);
    const t = new DataTexture(data, WIDTH, height, RGBAFormat, FloatType);
    t.minFilter = t.magFilter = NearestFilter;
    t.needsUpdate = true;
    return t;
  });
  const at = ivec2(screenCoordinate.xy);
  const texel = (k: number) => textureLoad(textures[k], at);
  let slot = 0;
  const inputs = c.args.map((kind): Node => {
    const k = slot;
    slot += SLOTS[kind];
    if (kind === 'float') return texel(k).x;
    if (kind === 'int') return int(texel(k).x);
    if (kind === 'mat4') return mat4(texel(k), texel(k + 1), texel(k + 2), texel(k + 3));
    if (kind === 'vec3') return texel(k).xyz;
    if (kind === 'mat3') return mat3(texel(k).xyz, texel(k + 1).xyz, texel(k + 2).xyz);
    return texel(k);
  });
  // the cases' lights: 1024 texels (256 lights) a row, as the WebGL classes' light texture
  const rows = Math.max(1, Math.ceil((args.data?.length ?? 0) / 4096));
  const lightTexture = new DataTexture(new Float32Array(4096 * rows), 1024, rows, RGBAFormat, FloatType);
  if (args.data) (lightTexture.image.data as Float32Array).set(args.data);
  lightTexture.needsUpdate = true;
  const caseIndex = at.y.mul(WIDTH).add(at.x);
  const lights = { data: texture(lightTexture), base: caseIndex.mul(args.lightsPerCase ?? 0) as unknown as Node<'int'> };
  // inside an Fn: the light sums are variables that statements add into
  const out = Fn(() => c.out(inputs, lights))();
  const index = float(caseIndex);
  const material = new MeshBasicNodeMaterial();
  material.fragmentNode = vec4(vec3(out as V3), index);
  const r = await gpuRenderer(args.backend, 4, 4);
  const target = new RenderTarget(WIDTH, height, { type: FloatType });
  const quad = new QuadMesh(material);
  r.setRenderTarget(target);
  quad.render(r);
  // the generated fragment shader, for tests of what a build-time choice leaves in it; the quad is
  // its own scene, as QuadMesh.render() passes it (three's typings want a Scene)
  const fragmentShader = args.shader ? (await r.debug.getShaderAsync(quad as unknown as Scene, quad.camera, quad)).fragmentShader : undefined;
  r.setRenderTarget(null);
  const pixels = (await r.readRenderTargetPixelsAsync(target, 0, 0, WIDTH, height)) as Float32Array;
  const values = new Array<number>(args.count * 4).fill(NaN);
  for (let p = 0; p < WIDTH * height; p++) {
    const i = Math.round(pixels[p * 4 + 3]);
    if (i < args.count) for (let ch = 0; ch < 3; ch++) values[i * 4 + ch] = pixels[p * 4 + ch];
  }
  target.dispose();
  material.dispose();
  for (const t of textures) t.dispose();
  lightTexture.dispose();
  return { values, fragmentShader, webgpu: (r.backend as unknown as { isWebGPUBackend?: boolean }).isWebGPUBackend === true };
}

// slPhongLightSlot — light number i of a light texture added to the sums at point p. The texture has
// the WebGL classes' layout (slLightData, written by writeLightTexels in
// src/materials/lighting/packLights.ts): four RGBA float texels a light (position, colorCutoff,
// spot as slPhongPackedLight takes them, then x the shadow slot), 256 lights a row, so light i is
// in row i / 256 at texels (i % 256)·4 … + 3 and any number of lights fits. The texture is a
// TextureNode (three's texture(dataTexture)), so that swapping its value for a bigger texture
// keeps the shader. shadowOf(slot) gives a slot's shadow factor; without it every light is lit.
// slLightSlotIncidence is its first half (the light's direction and colour at p), which a
// LightingModel's direct() takes.
// Twin: phongLightSlot in src/reference/lighting/sceneLights.ts (GLSL sibling: src/glsl/lighting/phongLightSlot.glsl)
import { int, ivec2 } from 'three/tsl';
import type { TextureNode } from 'three/webgpu';
import { intNode, type FloatIn, type Int, type IntIn, type Vec3, type Vec4 } from './types';
import type { SlLightSums, SlPhongOptions } from './phongLight';
import { slPackedLightIncidence, slPhongPackedLight } from './phongPackedLight';

export type SlShadowOf = (slot: Int) => FloatIn;

/** The light's four texels: position, colorCutoff, spot, and its shadow factor. */
function lightTexels(data: TextureNode, i: IntIn, shadowOf?: SlShadowOf) {
  const index = intNode(i).toVar();
  const at = ivec2(index.bitAnd(255).mul(4), index.shiftRight(8)).toVar();
  const texel = (k: number) => data.load(at.add(ivec2(k, 0))) as unknown as Vec4;
  const shadow = shadowOf ? shadowOf(int(texel(3).x)) : 1;
  return { position: texel(0), colorCutoff: texel(1), spot: texel(2), shadow };
}

/** The unit vector l towards light i of the texture and its colour × intensity × attenuation × shadow at p. */
export function slLightSlotIncidence(data: TextureNode, i: IntIn, p: Vec3, shadowOf?: SlShadowOf): { l: Vec3; cl: Vec3 } {
  const L = lightTexels(data, i, shadowOf);
  return slPackedLightIncidence(L.position, L.colorCutoff, L.spot, L.shadow, p);
}

export function slPhongLightSlot(
  sums: Pick<SlLightSums, 'diffuse' | 'specular'>,
  data: TextureNode,
  i: IntIn,
  p: Vec3,
  n: Vec3,
  e: Vec3,
  shininess: FloatIn,
  o: SlPhongOptions,
  shadowOf?: SlShadowOf,
): void {
  const L = lightTexels(data, i, shadowOf);
  slPhongPackedLight(sums, L.position, L.colorCutoff, L.spot, L.shadow, p, n, e, shininess, o);
}

import { ShaderChunk } from 'three';
import { SHADOW_BUDGET } from '../../params/lighting';

/** Shadow slots: 0 … 3 directional and spot lights (2D maps), 4 … 5 point lights (cube maps), 6 none. */
export const SHADOW_SLOTS_2D = SHADOW_BUDGET.directionalAndSpot;
export const SHADOW_SLOTS_POINT = SHADOW_BUDGET.point;// The slots' factors live in two vectors (see slShadowOf): SHADOW_BUDGET holds 2 to 4 of each kind.
export const NO_SHADOW_SLOT = SHADOW_SLOTS_2D + SHADOW_SLOTS_POINT;

/**
 * three's own shadow filters (getShadow: Basic, PCF, VSM; getPointShadow), taken from its
 * shadowmap_pars_fragment chunk with the scene-dependent names renamed: three writes its
 * light counts into NUM_* and defines USE_SHADOWMAP from the shadows present when a program
 * is built, which would tie our program to one light set. Ours are fixed (the budget) and
 * the filter type follows renderer.shadowMap.type (SL_SHADOWMAP_*). The maths stays three's.
 */
function threeShadowFunctions(stage: Stage): string {
  const chunk = ShaderChunk.shadowmap_pars_fragment;
  // The vertex stage has no pixel to take PCF's noise rotation from (one fixed rotation),
  // and three defines textureCube for fragment shaders only.
  return (stage === 'vertex' ? chunk.replaceAll('gl_FragCoord.xy', 'vec2( 0.0 )').replaceAll('textureCube(', 'texture(') : chunk)
    .replaceAll('USE_SHADOWMAP', 'SL_SHADOWS')
    .replaceAll('SHADOWMAP_TYPE_', 'SL_SHADOWMAP_')
    .replaceAll('NUM_SPOT_LIGHT_COORDS', '0')
    .replaceAll('NUM_SPOT_LIGHT_MAPS', '0')
    .replaceAll('NUM_SUN_LIGHT_SHADOWS', '0')
    .replaceAll('NUM_DIR_LIGHT_SHADOWS', '0')
    .replaceAll('NUM_SPOT_LIGHT_SHADOWS', '0')
    // keeps getPointShadow; its one-element uniform arrays are never read, so never active
    .replaceAll('NUM_POINT_LIGHT_SHADOWS', '1');
}

// One slot's shadow: the fragment's world position pushed along the world normal by the
// slot's normalBias, into the light's shadow space, filtered as three filters it. An empty
// slot (intensity 0) is skipped by a branch on a uniform, which a GPU takes for all its
// lanes at once (a CPU rasteriser like SwiftShader still pays for both sides).
// A program specialised to the scene (SL_SPECIALISED) has only the slots in use (SL_SHADOW_*_USED).
const slot2D = (i: number) => /* glsl */ `
#if !defined( SL_SPECIALISED ) || SL_SHADOW_2D_USED > ${i}
  if (slShadowParams[${i}].x > 0.0) slShadow2D[${i}] = slShadowFactor2D(slShadowMap[${i}], ${i}, worldPosition, worldNormal);
#endif`;
const slotPoint = (i: number) => /* glsl */ `
#if !defined( SL_SPECIALISED ) || SL_SHADOW_POINT_USED > ${i}
  if (slShadowParams[${SHADOW_SLOTS_2D + i}].x > 0.0) slShadowPoint[${i}] = slShadowFactorPoint(slPointShadowMap[${i}], ${SHADOW_SLOTS_2D + i}, worldPosition, worldNormal);
#endif`;
const range = (n: number) => Array.from({ length: n }, (_, i) => i);

type Stage = 'vertex' | 'fragment';

/**
 * The shadow code of a stage: uniforms, three's filters, slComputeShadows(worldPosition)
 * and slShadowOf(slot). Per fragment as three does it; in the vertex stage for Gouraud
 * lighting, where the shadow is one more term of the model evaluated at the vertex.
 */
export function shadowPars(stage: Stage): string {
  return /* glsl */ `
#define SL_NO_SHADOW ${NO_SHADOW_SLOT}
vec${SHADOW_SLOTS_2D} slShadow2D;
vec${SHADOW_SLOTS_POINT} slShadowPoint;
// The slot's factor by a one-hot select in registers: an array indexed by a per-pixel value is
// a memory gather per pixel on a CPU rasteriser (SwiftShader), and costs as much as the light.
float slShadowOf(int slot) {
#if defined( SL_SPECIALISED ) && SL_SHADOW_2D_USED == 0 && SL_SHADOW_POINT_USED == 0
  return 1.0; // no shadow in the scene
#else
  vec${SHADOW_SLOTS_2D} a = vec${SHADOW_SLOTS_2D}(equal(ivec${SHADOW_SLOTS_2D}(slot), ivec${SHADOW_SLOTS_2D}(${range(SHADOW_SLOTS_2D).join(', ')})));
  vec${SHADOW_SLOTS_POINT} b = vec${SHADOW_SLOTS_POINT}(equal(ivec${SHADOW_SLOTS_POINT}(slot), ivec${SHADOW_SLOTS_POINT}(${range(SHADOW_SLOTS_POINT).map((i) => SHADOW_SLOTS_2D + i).join(', ')})));
  return dot(a, slShadow2D) + dot(b, slShadowPoint) + float(slot == SL_NO_SHADOW);
#endif
}
#ifdef SL_SHADOWS
${threeShadowFunctions(stage)}
#if defined( SL_SHADOWMAP_PCF )
uniform sampler2DShadow slShadowMap[${SHADOW_SLOTS_2D}];
uniform samplerCubeShadow slPointShadowMap[${SHADOW_SLOTS_POINT}];
#define SL_SHADOW_2D sampler2DShadow
#define SL_SHADOW_CUBE samplerCubeShadow
#else
uniform sampler2D slShadowMap[${SHADOW_SLOTS_2D}];
uniform samplerCube slPointShadowMap[${SHADOW_SLOTS_POINT}];
#define SL_SHADOW_2D sampler2D
#define SL_SHADOW_CUBE samplerCube
#endif
// slShadowMatrix, slShadowParams and slShadowMapSize: in the block SlLights (litShaders.ts)

float slShadowFactor2D(SL_SHADOW_2D map, int i, vec3 worldPosition, vec3 worldNormal) {
  vec4 p = slShadowParams[i];
  vec4 coord = slShadowMatrix[i] * vec4(worldPosition + worldNormal * p.z, 1.0);
  return getShadow(map, slShadowMapSize[i].xy, p.x, p.y, p.w, coord);
}

float slShadowFactorPoint(SL_SHADOW_CUBE map, int i, vec3 worldPosition, vec3 worldNormal) {
#if defined( SL_SHADOWMAP_PCF ) || defined( SL_SHADOWMAP_BASIC )
  vec4 p = slShadowParams[i];
  vec4 size = slShadowMapSize[i];
  vec4 coord = slShadowMatrix[i] * vec4(worldPosition + worldNormal * p.z, 1.0);
  return getPointShadow(map, size.xy, p.x, p.y, p.w, coord, size.z, size.w);
#else
  return 1.0; // three has no VSM shadows for point lights
#endif
}
#endif

void slComputeShadows(vec3 worldPosition, vec3 worldNormal) {
  slShadow2D = vec${SHADOW_SLOTS_2D}(1.0);
  slShadowPoint = vec${SHADOW_SLOTS_POINT}(1.0);
#ifdef SL_SHADOWS
  if (!receiveShadow) return;
${range(SHADOW_SLOTS_2D).map(slot2D).join('')}
${range(SHADOW_SLOTS_POINT).map(slotPoint).join('')}
#endif
}
`;
}

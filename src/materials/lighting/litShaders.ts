import { expandShadingLabChunks } from '../glslChunks';
import { INLINE_LIGHTS } from '../../params/lighting';
import { NO_SHADOW_SLOT, shadowPars } from './shadowShaders';
import { LIGHT_COUNT_COLOR } from './lightCountView';

// The lights' uniforms (read by sl_phongSceneLights, sl_phongLightSlot, sl_probeIrradiance and
// the shadow code), declared here: library files declare none. The block's members in the
// order of LightPack's UniformsGroup (lightPack.ts), which lays them out as std140 does.
const lightUniforms = (stage: 'vertex' | 'fragment') => /* glsl */ `
layout(std140) uniform SlLights {
  vec3 slAmbientLight;
  mat3 slHemisphereGradient;
  vec3 slProbeQuadratic[ 6 ];
  mat4 slShadowMatrix[ ${NO_SHADOW_SLOT} ];
  vec4 slShadowParams[ ${NO_SHADOW_SLOT} ]; // x intensity (0 for an empty slot), y bias, z normalBias, w radius
  vec4 slShadowMapSize[ ${NO_SHADOW_SLOT} ]; // xy map size; zw the shadow camera's near and far (point lights)
  vec4 slLightRows[ ${INLINE_LIGHTS * 4} ]; // the first ${INLINE_LIGHTS} lights' texels again, for SL_INLINE_LIGHTS
  vec4 slClusterGrid; // tiles x, tiles y, depth slices, 1 if orthographic
  vec4 slClusterParams; // the slicing's scale and bias, the first clustered light's row, light indices a row
};
uniform highp sampler2D slLightData;
uniform int slLightCount;
#ifdef SL_CLUSTERED
uniform highp sampler2D slClusterTable;
uniform highp sampler2D slClusterIndices;
${stage === 'fragment' ? 'uniform mat4 projectionMatrix; // three sets it for every program; its fragment prefix does not declare it' : ''}
#endif
// The point the clusters are looked up at, in view space (whatever the lighting space).
vec3 slViewPosition;
#ifdef SL_DEBUG_LIGHT_COUNT
float slLightsEvaluated;
#endif
`;

// lightLoop 'unrolled': the light loop with the count written into the source
// (SL_UNROLLED_LIGHT_COUNT, replaced by LitMaterial), which three unrolls; a count cannot live
// in a library chunk, so sl_phongSceneLights calls this one with SL_UNROLLED_LIGHTS.
const UNROLLED_LIGHTS = /* glsl */ `
#ifdef SL_UNROLLED_LIGHTS
void slPhongUnrolledLights(inout SlLightSums sums, vec3 p, vec3 n, vec3 e, vec3 specularColor, float shininess) {
  #pragma unroll_loop_start
  for ( int i = 0; i < SL_UNROLLED_LIGHT_COUNT; i ++ ) {
    slPhongLightSlot(sums, UNROLLED_LOOP_INDEX, p, n, e, specularColor, shininess);
  }
  #pragma unroll_loop_end
#ifdef SL_DEBUG_LIGHT_COUNT
  slLightsEvaluated = float(SL_UNROLLED_LIGHT_COUNT);
#endif
}
#endif
`;

// lightLoop 'auto' with few lights: SL_INLINE_LIGHTS of them read from the block at constant
// indices, written out (the preprocessor keeps those below the count), as three's unrolled loop
// is, each with its shape SL_SHAPE_i compiled in.
const inlineLight = (i: number) => `#if SL_INLINE_LIGHTS > ${i}
  slPhongShapedLight(sums, SL_SHAPE_${i}, slLightRows[${4 * i}], slLightRows[${4 * i + 1}], slLightRows[${4 * i + 2}], slShadowOf(int(slLightRows[${4 * i + 3}].x)), p, n, e, specularColor, shininess);
#endif`;
const INLINE_LIGHT_LOOP = /* glsl */ `
#ifdef SL_INLINE_LIGHTS
void slPhongInlineLights(inout SlLightSums sums, vec3 p, vec3 n, vec3 e, vec3 specularColor, float shininess) {
${Array.from({ length: INLINE_LIGHTS }, (_, i) => inlineLight(i)).join('\n')}
#ifdef SL_DEBUG_LIGHT_COUNT
  slLightsEvaluated = float(SL_INLINE_LIGHTS);
#endif
}
#endif
`;

// Clustered culling: the lights every pixel reads (rows 0 … global − 1), then the list of the
// pixel's cluster (screen tile × depth slice, slClusterIndex), built on the CPU each frame
// from the lights' ranges (clusterData.ts).
const CLUSTERED_LIGHTS = /* glsl */ `
#ifdef SL_CLUSTERED
#include <sl_clusterIndex>
void slPhongClusteredLights(inout SlLightSums sums, vec3 p, vec3 n, vec3 e, vec3 specularColor, float shininess) {
  int global = int(slClusterParams.z);
  for (int i = 0; i < global; i++) slPhongLightSlot(sums, i, p, n, e, specularColor, shininess);
  ivec3 c = slClusterIndex(slViewPosition, projectionMatrix, slClusterGrid, slClusterParams.xy);
  vec2 cell = texelFetch(slClusterTable, ivec2(c.y * int(slClusterGrid.x) + c.x, c.z), 0).rg;
  int first = int(cell.x);
  int count = int(cell.y);
  int perRow = int(slClusterParams.w);
  for (int k = 0; k < count; k++) {
    int at = first + k;
    int light = int(texelFetch(slClusterIndices, ivec2(at - (at / perRow) * perRow, at / perRow), 0).r);
#ifdef SL_CLUSTER_SHAPE
    // every clustered light has this shape: slPhongLightSlot's fetches, the shaped light's terms
    ivec2 row = ivec2((light & 255) * 4, light >> 8);
    slPhongShapedLight(sums, SL_CLUSTER_SHAPE, texelFetch(slLightData, row, 0), texelFetch(slLightData, row + ivec2(1, 0), 0), texelFetch(slLightData, row + ivec2(2, 0), 0), slShadowOf(int(texelFetch(slLightData, row + ivec2(3, 0), 0).x)), p, n, e, specularColor, shininess);
#else
    slPhongLightSlot(sums, light, p, n, e, specularColor, shininess);
#endif
  }
#ifdef SL_DEBUG_LIGHT_COUNT
  slLightsEvaluated = float(global + count);
#endif
}
#endif
`;

/**
 * The lighting library for a stage: the uniforms and shadows (slShadowOf) it reads, then
 * `#include <sl_phongSceneLights>` and the eye vectors; three's resolver brings the rest.
 * Needs three's <common>, <bsdfs> and <lights_pars_begin> before it.
 */
export const lightingGlsl = (stage: 'vertex' | 'fragment'): string => /* glsl */ `${lightUniforms(stage)}
${shadowPars(stage)}
#include <sl_phongLightSlot>
#include <sl_phongPackedLight>
#include <sl_phongShapedLight>
${UNROLLED_LIGHTS}
${INLINE_LIGHT_LOOP}
${CLUSTERED_LIGHTS}
#include <sl_phongSceneLights>
#include <sl_diffuseBrdf>
#include <sl_specularBrdf>
#include <sl_eyeVectorView>
#include <sl_eyeVectorWorld>
`;

/** The lighting library of a fragment shader written out as one string (for a shader without three's #include). */
// A pure call with no arguments, so that a bundle without it drops the work (its arguments would be kept).
export const LIGHTING_GLSL = /* @__PURE__ */ (() => expandShadingLabChunks(lightingGlsl('fragment')))();

/**
 * A surface colour given by a function `vec4 slSurfaceColor()` (in `fragmentPars`): lit, it
 * multiplies c_d and c_a as a map does; unlit, it is the colour.
 */
export const SURFACE_COLOR_MAP = /* glsl */ `
  vec4 slSurface = slSurfaceColor();
#ifdef SL_LIT
  diffuseColor *= slSurface;
  slAmbientSurface = slSurface.rgb;
#else
  diffuseColor = vec4( slSurface.rgb, diffuseColor.a * slSurface.a );
#endif
`;

/**
 * What a material adds to the shared shader: its surface colour.
 * - `fragmentPars`: declarations; `fragmentMap` replaces three's `#include <map_fragment>`
 *   and must multiply `diffuseColor` by the surface and set `slAmbientSurface` (the part of
 *   the colour an own ambient colour c_a multiplies). Without it three's map_fragment runs.
 *   It may read `vSlUv`, the geometry's uv (passed only to a surface that reads it: an unread
 *   attribute still costs three a vertex-array check on every draw).
 * - `vertexPars`, `vertexBegin`: the vertex stage; vertexBegin runs after three's
 *   begin_vertex/morph/skinning/displacement chunks and may change `transformed`
 *   (object space) using `objectNormal`. A height map goes here.
 */
export interface SurfaceChunks {
  fragmentPars?: string;
  fragmentMap?: string;
  vertexPars?: string;
  vertexBegin?: string;
}

// The lighting space: view (three's) or world (SL_WORLD_SPACE), for both stages.
const SPACE = /* glsl */ `
vec3 slEyeVector(vec3 p) {
#ifdef SL_WORLD_SPACE
  return slEyeVectorWorld(p, cameraPosition, viewMatrix, isOrthographic);
#else
  return slEyeVectorView(p, isOrthographic);
#endif
}
`;

const VERTEX_LIGHTING_PARS = /* glsl */ `
#if defined( SL_LIT ) && defined( SL_VERTEX_SHADING )
#include <bsdfs>
#include <lights_pars_begin>
${lightingGlsl('vertex')}
${SPACE}
uniform vec3 specular;
uniform float shininess;
varying vec3 vSlAmbient;
varying vec3 vSlDiffuse;
varying vec3 vSlSpecular;
#ifdef SL_DEBUG_LIGHT_COUNT
varying float vSlLightsEvaluated;
#endif
#endif
`;

// Gouraud: the light sums at the vertex, interpolated; the material's colours (and maps)
// multiply them per fragment, as they would the per-fragment sums.
const VERTEX_LIGHTING = /* glsl */ `
#if defined( SL_LIT ) && defined( SL_VERTEX_SHADING )
#ifdef SL_WORLD_SPACE
  vec3 slP = slWorldPosition.xyz;
  vec3 slN = transformNormalByInverseViewMatrix(transformedNormal, viewMatrix);
#else
  vec3 slP = mvPosition.xyz;
  vec3 slN = normalize(transformedNormal);
#endif
  slComputeShadows(slWorldPosition.xyz, slShadowNormal); // every factor 1 without SL_SHADOWS
  slViewPosition = mvPosition.xyz;
  SlLightSums slSums = slPhongSceneLights(slP, slN, slEyeVector(slP), specular, max(shininess, 1e-4));
  vSlAmbient = slSums.ambient;
  vSlDiffuse = slSums.diffuse;
  vSlSpecular = slSums.specular;
#ifdef SL_DEBUG_LIGHT_COUNT
  vSlLightsEvaluated = slLightsEvaluated;
#endif
#endif
`;

// The world position and shadow normal, handed to the fragment stage only where it reads them:
// for shadows, or world-space lighting (a program specialised to an unshadowed scene in view
// space saves their interpolation at every pixel).
const WORLD_VARYINGS = /* glsl */ `#if defined( SL_LIT ) && ( !defined( SL_SPECIALISED ) || SL_SHADOW_2D_USED > 0 || SL_SHADOW_POINT_USED > 0 || defined( SL_WORLD_SPACE ) )
#define SL_WORLD_VARYINGS
varying vec3 vSlWorldPosition;
varying vec3 vSlShadowNormal;
#endif`;

/** Whether the surface reads the geometry's uv as vSlUv. */
const readsUv = (surface: SurfaceChunks): boolean => Object.values(surface).some((chunk) => chunk?.includes('vSlUv'));

/** three's meshphong vertex shader, chunk for chunk, with the lighting space and Gouraud lighting added. */
export function litVertexShader(surface: SurfaceChunks): string {
  const uv = readsUv(surface);
  return /* glsl */ `#define PHONG
varying vec3 vViewPosition;
${uv ? 'varying vec2 vSlUv;' : ''}
${WORLD_VARYINGS}
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <envmap_pars_vertex>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <normal_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
${VERTEX_LIGHTING_PARS}
${surface.vertexPars ?? ''}
void main() {
${uv ? '  vSlUv = uv;' : ''}
#include <uv_vertex>
#include <color_vertex>
#include <morphcolor_vertex>
#include <batching_vertex>
#include <beginnormal_vertex>
#include <morphinstance_vertex>
#include <morphnormal_vertex>
#include <skinbase_vertex>
#include <skinnormal_vertex>
#include <defaultnormal_vertex>
#include <normal_vertex>
#include <begin_vertex>
#include <morphtarget_vertex>
#include <skinning_vertex>
#include <displacementmap_vertex>
${surface.vertexBegin ?? ''}
#include <project_vertex>
#include <logdepthbuf_vertex>
#include <clipping_planes_vertex>
  vViewPosition = - mvPosition.xyz;
  // three's worldpos_vertex, unconditionally: world-space lighting and shadows read it
  vec4 slWorldPosition = vec4( transformed, 1.0 );
#ifdef USE_BATCHING
  slWorldPosition = batchingMatrix * slWorldPosition;
#endif
#ifdef USE_INSTANCING
  slWorldPosition = instanceMatrix * slWorldPosition;
#endif
  slWorldPosition = modelMatrix * slWorldPosition;
  // as three's shadowmap_vertex: the world normal the shadow lookup is offset along
  vec3 slShadowNormal = transformNormalByInverseViewMatrix( transformedNormal, viewMatrix );
#ifdef SL_WORLD_VARYINGS
  vSlWorldPosition = slWorldPosition.xyz;
  vSlShadowNormal = slShadowNormal;
#endif
  vec4 worldPosition = slWorldPosition;
#include <envmap_vertex>
#include <fog_vertex>
${VERTEX_LIGHTING}
}
`;
}

// three's lights_fragment_begin for our lights: the geometry, the light sums (per fragment,
// or the Gouraud ones from the vertex) and the irradiance that lights_fragment_end reads.
const LIGHTS_FRAGMENT_BEGIN = /* glsl */ `
  vec3 geometryPosition = - vViewPosition;
  vec3 geometryNormal = normal;
  vec3 geometryViewDir = ( isOrthographic ) ? vec3( 0, 0, 1 ) : normalize( vViewPosition );
  vec3 geometryClearcoatNormal = vec3( 0.0 );
#ifdef SL_VERTEX_SHADING
  SlLightSums slSums = SlLightSums(vSlAmbient, vSlDiffuse, vSlSpecular);
#ifdef SL_DEBUG_LIGHT_COUNT
  slLightsEvaluated = vSlLightsEvaluated;
#endif
#else
#ifdef SL_WORLD_VARYINGS
  slComputeShadows(vSlWorldPosition, vSlShadowNormal);
#endif
  slViewPosition = geometryPosition;
#ifdef SL_WORLD_SPACE
  vec3 slP = vSlWorldPosition;
  vec3 slN = transformNormalByInverseViewMatrix(normal, viewMatrix);
#else
  vec3 slP = geometryPosition;
  vec3 slN = normal;
#endif
  SlLightSums slSums = slPhongSceneLights(slP, slN, slEyeVector(slP), material.specularColor, material.specularShininess);
#endif
  reflectedLight.directDiffuse += slSums.diffuse * slDiffuseBrdf(material.diffuseColor);
  reflectedLight.directSpecular += slSpecularBrdf(slSums.specular, material.specularColor) * material.specularStrength;
  vec3 iblIrradiance = vec3( 0.0 );
  vec3 irradiance = slSums.ambient;
`;

const FRAGMENT_LIGHTING_PARS = /* glsl */ `
#ifdef SL_LIT
#include <bsdfs>
#include <lights_pars_begin>
${lightingGlsl('fragment')}
#ifdef SL_VERTEX_SHADING
varying vec3 vSlAmbient;
varying vec3 vSlDiffuse;
varying vec3 vSlSpecular;
#ifdef SL_DEBUG_LIGHT_COUNT
varying float vSlLightsEvaluated;
#endif
#endif
${SPACE}
#ifdef SL_DEBUG_LIGHT_COUNT
${LIGHT_COUNT_COLOR}
#endif
uniform vec3 slAmbient;
// The surface part of the colour (map, vertex colour, pattern …) without c_d: an own c_a multiplies it.
vec3 slAmbientSurface = vec3( 1.0 );
#include <envmap_physical_pars_fragment>
struct BlinnPhongMaterial {
  vec3 diffuseColor;
  vec3 specularColor;
  float specularShininess;
  float specularStrength;
};
// c_a × l_a: c_a is the diffuse colour, or (SL_OWN_AMBIENT) the material's own times the surface.
void RE_IndirectDiffuse_Sl( const in vec3 irradiance, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in BlinnPhongMaterial material, inout ReflectedLight reflectedLight ) {
#ifdef SL_OWN_AMBIENT
  reflectedLight.indirectDiffuse += irradiance * slDiffuseBrdf( slAmbient * slAmbientSurface );
#else
  reflectedLight.indirectDiffuse += irradiance * slDiffuseBrdf( material.diffuseColor );
#endif
}
#define RE_IndirectDiffuse RE_IndirectDiffuse_Sl
#endif
`;

// Lit: three's accumulation with our lights. Unlit: the surface colour as it is (MeshBasicMaterial).
const FRAGMENT_SHADING = /* glsl */ `
#ifdef SL_LIT
#include <lights_phong_fragment>
${LIGHTS_FRAGMENT_BEGIN}
#include <lights_fragment_maps>
#include <lights_fragment_end>
#include <aomap_fragment>
  vec3 outgoingLight = reflectedLight.directDiffuse + reflectedLight.indirectDiffuse + reflectedLight.directSpecular + reflectedLight.indirectSpecular + totalEmissiveRadiance;
#else
  reflectedLight.indirectDiffuse += vec3( 1.0 );
#include <aomap_fragment>
  vec3 outgoingLight = reflectedLight.indirectDiffuse * diffuseColor.rgb;
#endif
`;

// Three's map_fragment, then the map's colour for an own ambient colour.
const PHONG_MAP = /* glsl */ `
#include <map_fragment>
#ifdef USE_MAP
  slAmbientSurface = sampledDiffuseColor.rgb;
#endif
`;

/** three's meshphong fragment shader, chunk for chunk, with our lights and the material's surface. */
export function litFragmentShader(surface: SurfaceChunks): string {
  const uv = readsUv(surface);
  return /* glsl */ `#define PHONG
uniform vec3 diffuse;
uniform vec3 emissive;
uniform vec3 specular;
uniform float shininess;
uniform float opacity;
varying vec3 vViewPosition;
${uv ? 'varying vec2 vSlUv;' : ''}
${WORLD_VARYINGS}
#include <common>
#include <dithering_pars_fragment>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <aomap_pars_fragment>
#include <lightmap_pars_fragment>
#include <emissivemap_pars_fragment>
#include <envmap_common_pars_fragment>
#include <envmap_pars_fragment>
#include <fog_pars_fragment>
${FRAGMENT_LIGHTING_PARS}
#include <normal_pars_fragment>
#include <bumpmap_pars_fragment>
#include <normalmap_pars_fragment>
#include <specularmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
#include <sl_sRGBTransferOETF>
${surface.fragmentPars ?? ''}
void main() {
  vec4 diffuseColor = vec4( diffuse, opacity );
#include <clipping_planes_fragment>
  ReflectedLight reflectedLight = ReflectedLight( vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ) );
  vec3 totalEmissiveRadiance = emissive;
#include <logdepthbuf_fragment>
${surface.fragmentMap ?? PHONG_MAP}
#include <color_fragment>
#if defined( SL_LIT ) && ( defined( USE_COLOR ) || defined( USE_COLOR_ALPHA ) )
  slAmbientSurface *= vColor.rgb;
#endif
#include <alphamap_fragment>
#include <alphatest_fragment>
#include <alphahash_fragment>
#include <specularmap_fragment>
#include <normal_fragment_begin>
#include <normal_fragment_maps>
#include <emissivemap_fragment>
${FRAGMENT_SHADING}
#include <envmap_fragment>
#include <opaque_fragment>
#include <tonemapping_fragment>
#include <colorspace_fragment>
#include <fog_fragment>
#include <premultiplied_alpha_fragment>
#include <dithering_fragment>
#if defined( SL_LIT ) && defined( SL_DEBUG_LIGHT_COUNT )
  gl_FragColor = vec4( slLightCountColor( slLightsEvaluated ), 1.0 ); // the debug view, in display colours (its legend's)
#endif
}
`;
}

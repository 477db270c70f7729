import lambert from '../../glsl/lighting/lambert.glsl?raw';
import phongSpecular from '../../glsl/lighting/phongSpecular.glsl?raw';
import blinnSpecular from '../../glsl/lighting/blinnSpecular.glsl?raw';
import distanceAttenuation from '../../glsl/lighting/distanceAttenuation.glsl?raw';
import spotAttenuation from '../../glsl/lighting/spotAttenuation.glsl?raw';
import hemisphereIrradiance from '../../glsl/lighting/hemisphereIrradiance.glsl?raw';
import hemisphereAmbient from '../../glsl/lighting/hemisphereAmbient.glsl?raw';
import eyeVector from '../../glsl/lighting/eyeVector.glsl?raw';
import phongModel from '../../glsl/lighting/phongModel.glsl?raw';
import sceneLights from '../../glsl/lighting/sceneLights.glsl?raw';

/** Every lighting function file by name, in dependency order. */
export const LIGHTING_SOURCES = { lambert, phongSpecular, blinnSpecular, distanceAttenuation, spotAttenuation, hemisphereIrradiance, hemisphereAmbient, eyeVector, phongModel, sceneLights };
/** The lighting function library as one string. */
export const LIGHTING_GLSL = Object.values(LIGHTING_SOURCES).join('\n');

/**
 * What a material adds to the shared lit shader: its surface colour.
 * `fragment` must define `vec4 slSurfaceColor()`; its rgb multiplies c_d and c_a when lit
 * (or is the colour when unlit), its alpha is the output alpha. It may read the varyings
 * vSlUv (the geometry's uv), vSlPosition and vSlNormal (lighting space).
 */
export interface SurfaceChunks {
  fragment: string;
  vertexPars?: string;
  /**
   * Runs first in the vertex shader and may change `slObjectPosition` and `slObjectNormal`
   * (object space; start as the attributes): everything after — gl_Position, the lighting
   * position and normal, Gouraud lighting — uses them. A displacement map goes here.
   */
  vertexBegin?: string;
  vertexMain?: string;
}

// Shared by both stages: the material's terms and the eye vector in the lighting space.
// Colour per vertex comes from the colour attribute (vertexColors, RGB or RGBA), an
// InstancedMesh's instanceColor or a BatchedMesh's colours — three defines these
// differently in each stage, but SL_COLOR comes out the same in both.
const COMMON = /* glsl */ `
#if defined(USE_COLOR) || defined(USE_COLOR_ALPHA) || defined(USE_INSTANCING_COLOR) || defined(USE_BATCHING_COLOR)
#define SL_COLOR
#endif
varying vec2 vSlUv;
varying vec3 vSlPosition;
varying vec3 vSlNormal;
#ifdef SL_COLOR
varying vec4 vSlColor;
#endif
#if defined(SL_LIT) && defined(SL_VERTEX_SHADING)
varying vec3 vSlScaled;
varying vec3 vSlAdd;
#endif
#ifdef SL_LIT
${LIGHTING_GLSL}
uniform vec3 slEmissive;
uniform vec3 slAmbient;
uniform vec3 slDiffuse;
uniform vec3 slSpecular;
uniform float slShininess;

PhongSurface slSurface() {
  return PhongSurface(slEmissive, slAmbient, slDiffuse, slSpecular, slShininess);
}

vec3 slEyeVector(vec3 p) {
#ifdef SL_WORLD_SPACE
  return eyeVectorWorld(p, cameraPosition, viewMatrix, isOrthographic);
#else
  return eyeVectorView(p, isOrthographic);
#endif
}
#endif
`;

// three's own chunks for morph targets, skinning and batching: with them any Mesh,
// SkinnedMesh, InstancedMesh or BatchedMesh draws with these materials.
export function litVertexShader(surface: SurfaceChunks): string {
  return /* glsl */ `${COMMON}
#include <batching_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
${surface.vertexPars ?? ''}
void main() {
  vSlUv = uv;
#include <batching_vertex>
#include <morphinstance_vertex>
  vec3 objectNormal = vec3(normal);
#include <morphnormal_vertex>
#include <skinbase_vertex>
#include <skinnormal_vertex>
  vec3 transformed = vec3(position);
#include <morphtarget_vertex>
#include <skinning_vertex>
  vec3 slObjectPosition = transformed;
  vec3 slObjectNormal = objectNormal;
${surface.vertexBegin ?? ''}
#if defined(USE_INSTANCING) || defined(USE_BATCHING)
  // The instance's own transform comes before the object's (as three's project_vertex).
  mat4 slInstance = mat4(1.0);
#ifdef USE_BATCHING
  slInstance = batchingMatrix;
#endif
#ifdef USE_INSTANCING
  slInstance = instanceMatrix * slInstance;
#endif
  slObjectPosition = (slInstance * vec4(slObjectPosition, 1.0)).xyz;
  slObjectNormal = transpose(inverse(mat3(slInstance))) * slObjectNormal;
#endif
  vec4 mvPosition = modelViewMatrix * vec4(slObjectPosition, 1.0);
  gl_Position = projectionMatrix * mvPosition;
#ifdef SL_WORLD_SPACE
  vSlPosition = (modelMatrix * vec4(slObjectPosition, 1.0)).xyz;
  vSlNormal = normalize(transpose(inverse(mat3(modelMatrix))) * slObjectNormal);
#else
  vSlPosition = mvPosition.xyz;
  vSlNormal = normalize(normalMatrix * slObjectNormal);
#endif
#ifdef SL_COLOR
  vSlColor = vec4(1.0);
#ifdef USE_COLOR_ALPHA
  vSlColor *= color;
#elif defined(USE_COLOR)
  vSlColor.rgb *= color;
#endif
#ifdef USE_INSTANCING_COLOR
  vSlColor.rgb *= instanceColor.rgb;
#endif
#ifdef USE_BATCHING_COLOR
  vSlColor *= getBatchingColor(getIndirectIndex(gl_DrawID));
#endif
  // Morph-target colours: three's own chunk, applied to our colour as three applies it to vColor.
#define vColor vSlColor
#include <morphcolor_vertex>
#undef vColor
#endif
#if defined(SL_LIT) && defined(SL_VERTEX_SHADING)
  // Gouraud: the whole model at the vertex, vertex colour included; only colours are interpolated.
  PhongTerms t = phongSceneLights(slSurface(), vSlPosition, vSlNormal, slEyeVector(vSlPosition));
#ifdef SL_COLOR
  t.scaled *= vSlColor.rgb;
#endif
  vSlScaled = t.scaled;
  vSlAdd = t.add;
#endif
${surface.vertexMain ?? ''}
}
`;
}

export function litFragmentShader(surface: SurfaceChunks): string {
  return /* glsl */ `${COMMON}
uniform float opacity;
${surface.fragment}
void main() {
  vec4 surface = slSurfaceColor();
#ifdef SL_COLOR
#if defined(SL_LIT) && defined(SL_VERTEX_SHADING)
  surface.a *= vSlColor.a;
#else
  surface *= vSlColor;
#endif
#endif
#ifdef SL_LIT
#ifdef SL_VERTEX_SHADING
  PhongTerms t = PhongTerms(vSlScaled, vSlAdd);
#else
  PhongTerms t = phongSceneLights(slSurface(), vSlPosition, normalize(vSlNormal), slEyeVector(vSlPosition));
#endif
  vec3 color = phongColor(t, surface.rgb);
#else
  vec3 color = surface.rgb;
#endif
  gl_FragColor = vec4(color, surface.a * opacity);
#include <tonemapping_fragment>
#include <colorspace_fragment>
}
`;
}

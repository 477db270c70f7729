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

/** The lighting function library, in dependency order. */
export const LIGHTING_GLSL = [lambert, phongSpecular, blinnSpecular, distanceAttenuation, spotAttenuation, hemisphereIrradiance, hemisphereAmbient, eyeVector, phongModel, sceneLights].join('\n');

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
const COMMON = /* glsl */ `
varying vec2 vSlUv;
varying vec3 vSlPosition;
varying vec3 vSlNormal;
#ifdef USE_COLOR
varying vec3 vSlColor;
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

export function litVertexShader(surface: SurfaceChunks): string {
  return /* glsl */ `${COMMON}
${surface.vertexPars ?? ''}
void main() {
  vSlUv = uv;
  vec3 slObjectPosition = position;
  vec3 slObjectNormal = normal;
${surface.vertexBegin ?? ''}
  vec4 mvPosition = modelViewMatrix * vec4(slObjectPosition, 1.0);
  gl_Position = projectionMatrix * mvPosition;
#ifdef SL_WORLD_SPACE
  vSlPosition = (modelMatrix * vec4(slObjectPosition, 1.0)).xyz;
  vSlNormal = normalize(transpose(inverse(mat3(modelMatrix))) * slObjectNormal);
#else
  vSlPosition = mvPosition.xyz;
  vSlNormal = normalize(normalMatrix * slObjectNormal);
#endif
#ifdef USE_COLOR
  vSlColor = color;
#endif
#if defined(SL_LIT) && defined(SL_VERTEX_SHADING)
  // Gouraud: the whole model at the vertex, vertex colour included; only colours are interpolated.
  PhongTerms t = phongSceneLights(slSurface(), vSlPosition, vSlNormal, slEyeVector(vSlPosition));
#ifdef USE_COLOR
  t.scaled *= color;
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
#if defined(USE_COLOR) && !(defined(SL_LIT) && defined(SL_VERTEX_SHADING))
  surface.rgb *= vSlColor;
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

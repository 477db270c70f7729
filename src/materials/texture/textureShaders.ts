import { writtenOut } from '../glslChunks';
import { TEXTURE_SOURCES } from '../glslSources';
import { SURFACE_COLOR_MAP, type SurfaceChunks } from '../lighting/litShaders';

/** The texture function library written out as one string, for a fragment shader (it uses derivatives). */
export const TEXTURE_GLSL = /* @__PURE__ */ (() => writtenOut(Object.keys(TEXTURE_SOURCES)))(); // pure, no arguments: dropped when unused

// The surface colour: the map read with the chosen level control, or (SL_DISPLAY_LEVEL)
// the heat map of the level that control asks for. Derivatives are of the transformed
// uv, the coordinates the sampler really sees.
const FRAGMENT = /* glsl */ `
#include <sl_sampleBias>
#include <sl_sampleLevel>
#include <sl_sampleGrad>
#include <sl_mipLevelFromGradients>
#include <sl_levelColor>
#ifdef SL_MAP
uniform sampler2D slMap;
uniform mat3 slMapTransform;
uniform float slBias;
uniform float slLevel;
uniform float slGradScale;
uniform float slMaxLevel;
#endif
vec4 slSurfaceColor() {
#ifdef SL_MAP
  vec2 uv = (slMapTransform * vec3(vSlUv, 1.0)).xy;
#if defined(SL_DISPLAY_LEVEL)
  vec2 size = vec2(textureSize(slMap, 0));
#if defined(SL_LOD_LEVEL)
  float level = slLevel;
#elif defined(SL_LOD_GRAD)
  float level = slMipLevelFromGradients(dFdx(uv) * slGradScale, dFdy(uv) * slGradScale, size);
#else
  float level = slMipLevelFromGradients(dFdx(uv), dFdy(uv), size) + slBias;
#endif
  return vec4(slLevelColor(clamp(level, 0.0, slMaxLevel)), 1.0);
#elif defined(SL_LOD_LEVEL)
  return slSampleLevel(slMap, uv, slLevel);
#elif defined(SL_LOD_GRAD)
  return slSampleGrad(slMap, uv, slGradScale);
#else
  return slSampleBias(slMap, uv, slBias);
#endif
#else
  return vec4(1.0);
#endif
}
`;

// The height map, read in the vertex shader at an explicit level (no derivatives here).
// It runs first (vertexBegin), so the projection, the lighting position and Gouraud
// lighting all see the displaced vertex.
const VERTEX_PARS = /* glsl */ `
// The height map is ours (read at an explicit level), not three's displacementmap chunk.
#undef USE_DISPLACEMENTMAP
#ifdef SL_DISPLACEMENT
#include <sl_sampleLevel>
#include <sl_displaceByHeight>
uniform sampler2D slDisplacementMap;
uniform mat3 slDisplacementTransform;
uniform float slDisplacementScale;
uniform float slDisplacementLevel;
#endif
`;

const VERTEX_BEGIN = /* glsl */ `
#ifdef SL_DISPLACEMENT
  vec2 heightUv = (slDisplacementTransform * vec3(uv, 1.0)).xy;
  float height = slSampleLevel(slDisplacementMap, heightUv, slDisplacementLevel).r;
  transformed = slDisplaceByHeight(transformed, objectNormal, height, slDisplacementScale);
#endif
`;

export const TEXTURE_SURFACE: SurfaceChunks = { fragmentPars: FRAGMENT, fragmentMap: SURFACE_COLOR_MAP, vertexPars: VERTEX_PARS, vertexBegin: VERTEX_BEGIN };

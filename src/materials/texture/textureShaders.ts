import sampleBias from '../../glsl/texture/sampleBias.glsl?raw';
import sampleLevel from '../../glsl/texture/sampleLevel.glsl?raw';
import sampleGrad from '../../glsl/texture/sampleGrad.glsl?raw';
import mipLevelFromGradients from '../../glsl/texture/mipLevelFromGradients.glsl?raw';
import mipLevel from '../../glsl/texture/mipLevel.glsl?raw';
import levelColor from '../../glsl/texture/levelColor.glsl?raw';
import displaceByHeight from '../../glsl/texture/displaceByHeight.glsl?raw';
import { SURFACE_COLOR_MAP, type SurfaceChunks } from '../lighting/litShaders';

/** Every texture GLSL function file by its function's name (src/glsl/texture), in dependency order. */
export const TEXTURE_SOURCES = { sampleBias, sampleLevel, sampleGrad, mipLevelFromGradients, mipLevel, levelColor, displaceByHeight } as const;

/** The texture function library, in dependency order (fragment shader: it uses derivatives). */
export const TEXTURE_GLSL = Object.values(TEXTURE_SOURCES).join('\n');

// The surface colour: the map read with the chosen level control, or (SL_DISPLAY_LEVEL)
// the heat map of the level that control asks for. Derivatives are of the transformed
// uv, the coordinates the sampler really sees.
const FRAGMENT = /* glsl */ `
${TEXTURE_GLSL}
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
  float level = mipLevelFromGradients(dFdx(uv) * slGradScale, dFdy(uv) * slGradScale, size);
#else
  float level = mipLevel(uv, size) + slBias;
#endif
  return vec4(levelColor(clamp(level, 0.0, slMaxLevel)), 1.0);
#elif defined(SL_LOD_LEVEL)
  return sampleLevel(slMap, uv, slLevel);
#elif defined(SL_LOD_GRAD)
  return sampleGrad(slMap, uv, slGradScale);
#else
  return sampleBias(slMap, uv, slBias);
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
${sampleLevel}
${displaceByHeight}
uniform sampler2D slDisplacementMap;
uniform mat3 slDisplacementTransform;
uniform float slDisplacementScale;
uniform float slDisplacementLevel;
#endif
`;

const VERTEX_BEGIN = /* glsl */ `
#ifdef SL_DISPLACEMENT
  vec2 heightUv = (slDisplacementTransform * vec3(uv, 1.0)).xy;
  float height = sampleLevel(slDisplacementMap, heightUv, slDisplacementLevel).r;
  transformed = displaceByHeight(transformed, objectNormal, height, slDisplacementScale);
#endif
`;

export const TEXTURE_SURFACE: SurfaceChunks = { fragmentPars: FRAGMENT, fragmentMap: SURFACE_COLOR_MAP, vertexPars: VERTEX_PARS, vertexBegin: VERTEX_BEGIN };

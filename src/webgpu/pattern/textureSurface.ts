// TextureMaterial's surface as nodes, composed from src/tsl/texture: the map read with the chosen
// level control, or ('level' display) the heat map of the level that control asks for.
// Derivatives are of the transformed uv, the coordinates the sampler really sees.
import { clamp, exp2, int, texture, textureSize, uv, vec2, vec3, vec4 } from 'three/tsl';
import type { Node, TextureNode, UniformNode } from 'three/webgpu';
import type { Matrix3 } from 'three';
import { slLevelColor, slMipLevelFromGradients, slSampleBias, slSampleLevel } from '../../tsl/texture/index';
import { dFdxWebGL, dFdyWebGL } from './webglDerivatives';

export interface TextureNodes {
  map: TextureNode;
  mapTransform: UniformNode<'mat3', Matrix3>;
  bias: UniformNode<'float', number>;
  level: UniformNode<'float', number>;
  gradScale: UniformNode<'float', number>;
  maxLevel: UniformNode<'float', number>;
}

/** The surface colour (linear RGBA) for a `lod` control and a `display`; `wgsl`: native WebGPU's backend. */
export function textureSurface(n: TextureNodes, lod: string, display: string, wgsl: boolean): Node<'vec4'> {
  const p = n.mapTransform.mul(vec3(uv(), 1)).xy.toVar('slMapUv') as unknown as Node<'vec2'>;
  if (display === 'level') {
    const size = vec2(textureSize(n.map, int(0)) as unknown as Node<'ivec2'>) as unknown as Node<'vec2'>; // level 0's texels, as textureSize(slMap, 0)
    const dx = dFdxWebGL(p), dy = dFdyWebGL(p);
    const level =
      lod === 'level' ? n.level : lod === 'grad' ? slMipLevelFromGradients(dx.mul(n.gradScale), dy.mul(n.gradScale), size) : slMipLevelFromGradients(dx, dy, size).add(n.bias);
    return vec4(slLevelColor(clamp(level, 0, n.maxLevel)), 1);
  }
  if (lod === 'level') return slSampleLevel(n.map, p, n.level) as unknown as Node<'vec4'>;
  // GLSL's implicit level is WebGL's already (the same rasteriser and conventions)
  if (lod === 'auto' && !wgsl) return slSampleBias(n.map, p, n.bias) as unknown as Node<'vec4'>;
  const dx = dFdxWebGL(p), dy = dFdyWebGL(p);
  if (lod === 'grad') return texture(n.map, p).grad(dx.mul(n.gradScale), dy.mul(n.gradScale)) as unknown as Node<'vec4'>;
  // 'auto' on WGSL: the hardware's level + bias, read with WebGL's derivatives (webglDerivatives.ts)
  // rather than the sampler's own (the quad's upper row). Gradients × 2^bias are log2 of the footprint + bias, the biased level,
  // and keep the footprint's shape (its anisotropy).
  const scale = exp2(n.bias);
  return texture(n.map, p).grad(dx.mul(scale), dy.mul(scale)) as unknown as Node<'vec4'>;
}

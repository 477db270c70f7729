// TextureMaterial's surface as nodes, composed from src/tsl/texture: the map read with the chosen
// level control, or ('level' display) the heat map of the level that control asks for.
// Derivatives are of the transformed uv, the coordinates the sampler really sees.
import { clamp, int, textureSize, uv, vec2, vec3, vec4 } from 'three/tsl';
import type { Node, TextureNode, UniformNode } from 'three/webgpu';
import type { Matrix3 } from 'three';
import { dFdxFine, dFdyFine } from '../../tsl/aa/fineDerivatives';
import { slLevelColor, slMipLevelFromGradients, slSampleBias, slSampleGrad, slSampleLevel } from '../../tsl/texture/index';

export interface TextureNodes {
  map: TextureNode;
  mapTransform: UniformNode<'mat3', Matrix3>;
  bias: UniformNode<'float', number>;
  level: UniformNode<'float', number>;
  gradScale: UniformNode<'float', number>;
  maxLevel: UniformNode<'float', number>;
}

/** The surface colour (linear RGBA) for a `lod` control and a `display`. */
export function textureSurface(n: TextureNodes, lod: string, display: string): Node<'vec4'> {
  const p = n.mapTransform.mul(vec3(uv(), 1)).xy.toVar('slMapUv') as unknown as Node<'vec2'>;
  if (display === 'level') {
    const size = vec2(textureSize(n.map, int(0)) as unknown as Node<'ivec2'>) as unknown as Node<'vec2'>; // level 0's texels, as textureSize(slMap, 0)
    const dx = dFdxFine(p), dy = dFdyFine(p);
    const level =
      lod === 'level' ? n.level : lod === 'grad' ? slMipLevelFromGradients(dx.mul(n.gradScale), dy.mul(n.gradScale), size) : slMipLevelFromGradients(dx, dy, size).add(n.bias);
    return vec4(slLevelColor(clamp(level, 0, n.maxLevel)), 1);
  }
  if (lod === 'level') return slSampleLevel(n.map, p, n.level) as unknown as Node<'vec4'>;
  if (lod === 'grad') return slSampleGrad(n.map, p, n.gradScale) as unknown as Node<'vec4'>;
  return slSampleBias(n.map, p, n.bias) as unknown as Node<'vec4'>;
}

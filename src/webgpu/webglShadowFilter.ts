// WebGLRenderer's PCF shadow filter as a shadow filter node for WebGPURenderer. Both renderers
// take five taps on a Vogel disk turned per pixel by interleaved gradient noise, but three's shadow
// nodes read the noise at the pixel counted from the top (WebGPU's screenCoordinate) and lay the
// disk in a shadow map whose v runs downwards, while WebGLRenderer's chunks count from the bottom
// (gl_FragCoord) with v upwards. Each penumbra pixel then averages other taps: up to 13/255 apart
// at radius 1, 22/255 at radius 3. This filter takes WebGL's taps on either backend. It is the
// light's choice, not a material's: three builds one shadow node per light, shared by every
// material that receives it, so set it on the light (light.shadow.filterNode).
import { Fn, int, interleavedGradientNoise, reference, renderGroup, screenCoordinate, screenSize, texture, vec2, vogelDiskSample } from 'three/tsl';
import type { LightShadow, Texture } from 'three';
import type { Node } from 'three/webgpu';

type F = Node<'float'>;
type V2 = Node<'vec2'>;
interface FilterInputs {
  depthTexture: Texture & { isArrayTexture?: boolean };
  shadowCoord: Node<'vec3'>;
  shadow: LightShadow;
  depthLayer: F;
}
type Sampled = { compare(z: F): F; depth(layer: F): Sampled };

const TAPS = 5;

const filter = Fn((args: { readonly [key: string]: unknown }) => {
  const { depthTexture, shadowCoord, shadow, depthLayer } = args as unknown as FilterInputs;
  const tap = (uv: V2): F => {
    let depth = texture(depthTexture, uv) as unknown as Sampled;
    if (depthTexture.isArrayTexture) depth = depth.depth(depthLayer);
    return depth.compare(shadowCoord.z);
  };
  const mapSize = reference('mapSize', 'vec2', shadow).setGroup(renderGroup) as unknown as V2;
  const radius = reference('radius', 'float', shadow).setGroup(renderGroup) as unknown as F;
  // WebGL's disk in this map's coordinates: v flipped
  const scale = vec2(radius, radius.negate()).div(mapSize);
  // gl_FragCoord.xy: x as screenCoordinate's, y counted from the bottom of the target
  const fragCoord = vec2(screenCoordinate.x, screenSize.y.sub(screenCoordinate.y));
  const phi = interleavedGradientNoise(fragCoord).mul(2 * Math.PI);
  let sum = tap(shadowCoord.xy.add(vogelDiskSample(int(0), int(TAPS), phi).mul(scale)));
  for (let i = 1; i < TAPS; i++) sum = sum.add(tap(shadowCoord.xy.add(vogelDiskSample(int(i), int(TAPS), phi).mul(scale))));
  return sum.mul(1 / TAPS);
});

/**
 * The shadow filter of WebGLRenderer's PCFShadowMap for WebGPURenderer (set
 * `light.shadow.filterNode = webglShadowFilter` with `renderer.shadowMap.type = PCFShadowMap`):
 * the same taps and per-pixel rotation as WebGLRenderer, so a directional or spot light's
 * penumbra is the WebGL one. Point lights keep three's cube-map filter.
 */
export const webglShadowFilter = filter as unknown as (inputs: FilterInputs) => F;

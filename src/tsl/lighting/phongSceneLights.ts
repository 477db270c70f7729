// slPhongSceneLights — the lights of a scene at point p (unit normal n, unit eye vector e), as light
// sums, in the WebGL classes' data layout: ambient and hemisphere lights folded into
// base + gradient·n (slHemisphereAmbient), then `count` lights of the light texture from row
// `first` (0 unless given) through slPhongLightSlot. The count is a node, so a scene's lights
// may come and go with no new shader. A light probe's irradiance, where there is one, is the
// caller's to add (slProbeIrradiance), as PackedLighting leaves probes to three's own nodes.
// Call it inside a TSL Fn: the sums are variables the loop adds into.
// Twin: phongSceneLights in src/reference/lighting/sceneLights.ts (GLSL sibling: src/glsl/lighting/phongSceneLights.glsl)
import { Loop, vec3 } from 'three/tsl';
import type { TextureNode } from 'three/webgpu';
import { intNode, type FloatIn, type Int, type IntIn, type Mat3, type Vec3 } from './types';
import { slHemisphereAmbient } from './hemisphereAmbient';
import type { SlLightSums, SlPhongOptions } from './phongLight';
import { slPhongLightSlot, type SlShadowOf } from './phongLightSlot';

export interface SlSceneLights {
  /** base ambient: ambient lights plus the hemisphere lights' mean */
  ambient: Vec3;
  /** the hemisphere lights' gradient (packLights' hemisphereGradient) */
  gradient: Mat3;
  /** the light texture (four RGBA texels a light, 256 lights a row) */
  data: TextureNode;
  count: IntIn;
  first?: IntIn;
}

export function slPhongSceneLights(lights: SlSceneLights, p: Vec3, n: Vec3, e: Vec3, shininess: FloatIn, o: SlPhongOptions, shadowOf?: SlShadowOf): SlLightSums {
  const sums: SlLightSums = {
    ambient: slHemisphereAmbient(n, lights.ambient, lights.gradient).toVar(),
    diffuse: vec3(0).toVar(),
    specular: vec3(0).toVar(),
  };
  const first = intNode(lights.first ?? 0).toVar();
  Loop({ start: first, end: first.add(intNode(lights.count)), type: 'int', condition: '<' }, ({ i }: { i: Int }) => {
    slPhongLightSlot(sums, lights.data, i, p, n, e, shininess, o, shadowOf);
  });
  return sums;
}

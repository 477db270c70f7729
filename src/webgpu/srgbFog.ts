// Fog mixed as the WebGL classes (and three's WebGL materials) mix it: into the colour already
// converted to the output's sRGB, with the fog colour converted too (WebGLMaterials gives fogColor
// in the output colour space). three's node materials mix in linear, before the final pass's
// conversion, which differs by up to 12/255 (p99) under fog. Here the mix is done in sRGB and
// converted back to linear, so that the final pass's conversion gives the WebGL colour exactly.
// A scene's own fogNode is left to three.
import { SRGBColorSpace, type Fog, type FogExp2 } from 'three';
import { densityFogFactor, mix, rangeFogFactor, reference, vec4 } from 'three/tsl';
import type { Node, NodeBuilder } from 'three/webgpu';

type V3 = Node<'vec3'>;
type V4 = Node<'vec4'>;
type Convertible = V3 & { workingToColorSpace(space: string): V3; colorSpaceToWorking(space: string): V3 };
const toSRGB = (c: V3) => (c as Convertible).workingToColorSpace(SRGBColorSpace);
const toWorking = (c: V3) => (c as Convertible).colorSpaceToWorking(SRGBColorSpace);

/** The fogged colour, or null where three's own fog is to be used (no fog, a fog node, a linear output). */
export function srgbFog(builder: NodeBuilder, outputNode: V4): V4 | null {
  const b = builder as unknown as { fogNode: Node | null; scene: { fog: Fog | FogExp2 | null; fogNode?: Node }; renderer: { outputColorSpace: string } };
  const fog = b.scene?.fog;
  if (!b.fogNode || !fog || b.scene.fogNode || b.renderer.outputColorSpace !== SRGBColorSpace) return null;
  const factor = (fog as Fog).isFog
    ? rangeFogFactor(reference('near', 'float', fog) as unknown as Node<'float'>, reference('far', 'float', fog) as unknown as Node<'float'>)
    : densityFogFactor(reference('density', 'float', fog) as unknown as Node<'float'>);
  const color = reference('color', 'color', fog) as unknown as V3;
  const mixed = mix(toSRGB(outputNode.rgb), toSRGB(color), factor as unknown as Node<'float'>) as unknown as V3;
  // a colour-space node is a vec4 whatever it converts: its rgb, with the output's alpha
  return vec4((toWorking(mixed) as unknown as V4).rgb, outputNode.a);
}

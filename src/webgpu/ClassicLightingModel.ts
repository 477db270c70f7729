// The lecture's local lighting model as a TSL LightingModel, beside three's PhongLightingModel:
//   direct:   diffuse += max(n·l, 0)·c_light·c_d,  specular += s·c_light·c_s
//   indirect: c_a·l_a (l_a: what three's ambient, hemisphere and probe lights put in `irradiance`)
// with no π factors and the highlight s of the specular model, from the library's TSL functions.
// Every light three's LightsNode or PackedLighting hands to direct() goes through the same code.
// With `sums` (Gouraud) it keeps the light sums alone, for the fragment stage to colour.
import { diffuseColor, faceForward, materialShininess, normalView, positionViewDirection, specularColor } from 'three/tsl';
import { LightingModel, type LightingModelDirectInput, type Node, type NodeBuilder } from 'three/webgpu';
import { slLambert } from '../tsl/lighting/lambert';
import type { SlLightSums } from '../tsl/lighting/phongLight';
import { slSpecularTerm, type SpecularModel } from '../tsl/lighting/specularTerm';

type V3 = Node<'vec3'>;
/** The surface colour (map × vertex colour): three's diffuseColor, as PhongModelNodeMaterial sets it up. */
const surface = () => (diffuseColor as unknown as Node<'vec4'>).rgb;

export interface ClassicModelOptions {
  specularModel: SpecularModel;
  twoSided: boolean;
  /** c_d: the material's diffuse colour (three's diffuseColor is then the surface colour: map × vertex colour). */
  diffuse: V3;
  /** c_a: the ambient colour, c_d itself where the material has none (three's convention). */
  ambient: V3;
  /** Where given, the light sums go there (variables of the stage the lights are built in), uncoloured. */
  sums?: SlLightSums;
}

interface IndirectContext {
  irradiance: V3;
  ambientOcclusion: Node<'float'>;
  reflectedLight: { indirectDiffuse: V3 };
}

export class ClassicLightingModel extends LightingModel {
  constructor(readonly options: ClassicModelOptions) {
    super();
  }

  override direct(input: LightingModelDirectInput): void {
    const l = input.lightDirection as V3;
    const cl = input.lightColor as V3;
    const reflectedLight = input.reflectedLight as unknown as { directDiffuse: V3; directSpecular: V3 };
    const e = positionViewDirection as unknown as V3;
    const n0 = normalView as unknown as V3;
    // the lecture's |n·l|: the normal turned towards each light
    const n = this.options.twoSided ? (faceForward(n0, l.negate(), n0) as V3) : n0;
    const diffuse = slLambert(n, l).mul(cl);
    const specular = slSpecularTerm(n, l, e, materialShininess as unknown as Node<'float'>, this.options.specularModel).mul(cl);
    const { sums } = this.options;
    if (sums) {
      sums.diffuse.addAssign(diffuse);
      sums.specular.addAssign(specular);
      return;
    }
    reflectedLight.directDiffuse.addAssign(diffuse.mul(this.options.diffuse).mul(surface()));
    reflectedLight.directSpecular.addAssign(specular.mul(specularColor as unknown as V3));
  }

  override indirect(builder: NodeBuilder): void {
    const { irradiance, ambientOcclusion, reflectedLight } = builder.context as unknown as IndirectContext;
    if (this.options.sums) {
      this.options.sums.ambient.assign(irradiance);
      return;
    }
    reflectedLight.indirectDiffuse.addAssign(irradiance.mul(this.options.ambient).mul(surface()));
    reflectedLight.indirectDiffuse.mulAssign(ambientOcclusion);
  }
}

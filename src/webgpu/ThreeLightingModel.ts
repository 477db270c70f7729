// brdf 'three' where PhongModelMaterial goes past MeshPhongMaterial: an own ambient colour c_a,
// the lecture's two-sided |n·l|, and specularModel 'phong' (the energy-normalised Phong lobe
// (p + 2)/(2π) in place of Blinn-Phong's (p/2 + 1)/(4π)), each as the GLSL's slPhongLight has it.
// The rest is three's PhongLightingModel's maths (Lambert/π, Schlick Fresnel); where none of the
// three is asked for, the material uses three's PhongLightingModel itself.
import { BRDF_Lambert, F_Schlick, diffuseColor, dot, faceForward, materialSpecularStrength, normalView, positionViewDirection, pow, saturate, shininess, specularColor } from 'three/tsl';
import { PhongLightingModel, type LightingModelDirectInput, type Node, type NodeBuilder } from 'three/webgpu';
import { slPhongSpecular } from '../tsl/lighting/phongSpecular';
import type { SpecularModel } from '../tsl/lighting/specularTerm';

type V3 = Node<'vec3'>;
type F = Node<'float'>;
const node = <T>(n: unknown) => n as T;
// three's BSDF Fns, typed loosely by three's typings
const lambert = BRDF_Lambert as unknown as (input: { diffuseColor: V3 }) => V3;
const schlick = F_Schlick as unknown as (input: { f0: V3; f90: number; dotVH: F }) => V3;
/** The surface colour (map × vertex colour): three's diffuseColor, as PhongModelNodeMaterial sets it up. */
const surfaceColor = () => node<Node<'vec4'>>(diffuseColor).rgb;

export interface ThreeModelOptions {
  specularModel: SpecularModel;
  twoSided: boolean;
  /** c_d and c_a (c_d where the material has none); three's diffuseColor is the surface colour alone. */
  diffuse: V3;
  ambient: V3;
}

export class ThreeLightingModel extends PhongLightingModel {
  constructor(readonly options: ThreeModelOptions) {
    super();
  }

  override direct(input: LightingModelDirectInput): void {
    const l = node<V3>(input.lightDirection);
    const cl = node<V3>(input.lightColor);
    const reflected = node<{ directDiffuse: V3; directSpecular: V3 }>(input.reflectedLight);
    const e = node<V3>(positionViewDirection);
    const n0 = node<V3>(normalView);
    const n = this.options.twoSided ? node<V3>(faceForward(n0, l.negate(), n0)) : n0;
    const irradiance = node<V3>(saturate(dot(n, l)).mul(cl));
    reflected.directDiffuse.addAssign(irradiance.mul(lambert({ diffuseColor: this.options.diffuse.mul(surfaceColor()) })));
    const h = l.add(e).normalize();
    const F = schlick({ f0: node<V3>(specularColor), f90: 1.0, dotVH: node<F>(saturate(dot(e, h))) });
    const p = node<F>(shininess);
    // three's D_BlinnPhong × G_BlinnPhong_Implicit (0.25), or the normalised Phong lobe
    const lobe = this.options.specularModel === 'phong' ? p.add(2).mul(0.5 / Math.PI).mul(slPhongSpecular(n, l, e, p)) : p.mul(0.5).add(1).mul(0.25 / Math.PI).mul(pow(node<F>(saturate(dot(n, h))), p));
    reflected.directSpecular.addAssign(irradiance.mul(F).mul(lobe).mul(node<F>(materialSpecularStrength)));
  }

  override indirect(builder: NodeBuilder): void {
    const { irradiance, ambientOcclusion, reflectedLight } = builder.context as unknown as { irradiance: V3; ambientOcclusion: F; reflectedLight: { indirectDiffuse: V3 } };
    reflectedLight.indirectDiffuse.addAssign(irradiance.mul(lambert({ diffuseColor: this.options.ambient.mul(surfaceColor()) })));
    reflectedLight.indirectDiffuse.mulAssign(ambientOcclusion);
  }
}

import { DoubleSide, FrontSide, MeshPhongMaterial, type Color, type Texture } from 'three';
import { PhongModelMaterial, type ParamValue, type PhongModelOptions } from '../../../index';
import { fixedLightsFor } from './fixedLight';

type Values = Record<string, ParamValue>;

/** The page's values a material set is made from: the material's own (m.*) and the page's. */
export interface MaterialInputs {
  /** The material's values, colours as lit (already as written for the lecture's colours). */
  material: Values;
  page: Values;
  texture: Texture;
}

// The right half when comparing ours with ours: one setting the other way.
const other = <T>(on: boolean, value: T, a: T, b: T): T => (on ? (value === a ? b : a) : value);

/**
 * The materials the page compares: ours, ours with one setting the other way (`alt`), and
 * three's MeshPhongMaterial given the same numbers. Ours is set through its public options;
 * three's through its own fields.
 */
export class MaterialSet {
  readonly ours = new PhongModelMaterial();
  readonly alt = new PhongModelMaterial();
  readonly theirs = new MeshPhongMaterial();

  constructor() {
    // three names a program after its material's name: that is how the overlay counts them.
    this.ours.name = this.alt.name = 'PhongModelMaterial';
    this.theirs.name = 'MeshPhongMaterial';
  }

  update({ material, page, texture }: MaterialInputs): void {
    const options = {
      ...material,
      vertexColors: page.colorSource === 'vertex',
      map: page.colorSource === 'texture' ? texture : null,
      fixedLights: fixedLightsFor(page.fixedLight as string, page.fixedIntensity as number),
    } as PhongModelOptions; // the page's values, validated again by setOptions
    this.ours.setOptions(options);
    const c = page.compare;
    this.alt.setOptions({
      ...options,
      brdf: other(c === 'other brdf', options.brdf, 'classic', 'three'),
      shading: other(c === 'other shading', options.shading, 'fragment', 'vertex'),
      specularModel: other(c === 'other specular model', options.specularModel, 'blinn', 'phong'),
      twoSided: other(c === 'other twoSided', options.twoSided, true, false),
      fixedLights: fixedLightsFor(page.fixedLight as string, page.fixedIntensity as number, c === 'other frame'),
    });
    // The plane shows both faces (three's DoubleSide: the back face's normal turned towards the
    // viewer), so that without twoSided a back face lit from behind is dark, not gone.
    this.ours.side = this.alt.side = page.probe === 'plane' ? DoubleSide : FrontSide;
    this.updateTheirs(material);
  }

  private updateTheirs(m: Values): void {
    const t = this.theirs;
    t.color.copy(m.diffuse as Color);
    t.emissive.copy(m.emissive as Color);
    t.specular.copy(m.specular as Color);
    t.shininess = m.shininess as number;
    t.flatShading = false;
    t.vertexColors = this.ours.vertexColors;
    t.map = this.ours.map;
    t.side = this.ours.side;
    t.needsUpdate = true;
  }

  dispose(): void {
    this.ours.dispose();
    this.alt.dispose();
    this.theirs.dispose();
  }
}

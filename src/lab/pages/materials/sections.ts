import { MeshPhongMaterial, MeshPhysicalMaterial, MeshStandardMaterial, type Color, type Material } from 'three';
import { PhongModelMaterial, toPhongModel } from '../../../index';
import type { ParamValue } from '../../../params/schema';
import { normalsMaterial } from './normalsShader';

type Values = Record<string, ParamValue>;

/** What one section draws: a material per column, their labels, and how its lights and camera stand. */
export interface Section {
  materials: Material[];
  labels: string[];
  /** Per column: three's lights × π (its physically based materials divide by π; the lecture's model does not). */
  timesPi: boolean[];
  /** The mesh's vertical scale (the normals section squashes the sphere). */
  scaleY: number;
  /** How far the camera stands, so that every column holds its whole sphere. */
  distance: number;
}

const phong = (v: Values) => ({ color: (v.color as Color).clone(), specular: (v.specular as Color).clone(), shininess: v.shininess as number });
const standard = (v: Values) => ({ color: (v.color as Color).clone(), metalness: v.metalness as number, roughness: v.roughness as number });

function fourMaterials(v: Values): Section {
  const p = phong(v);
  return {
    materials: [
      new PhongModelMaterial({ diffuse: p.color, specular: p.specular, shininess: p.shininess }),
      new MeshPhongMaterial(p),
      new MeshStandardMaterial(standard(v)),
      new MeshPhysicalMaterial({ ...standard(v), clearcoat: 1, clearcoatRoughness: 0.08 }),
    ],
    labels: [
      'ShaderMaterial — whatever we tell it: ours, the lecture’s model',
      'MeshPhongMaterial — the model we discussed (÷ π, normalised highlight)',
      'MeshStandardMaterial — metalness and roughness',
      'MeshPhysicalMaterial — more: a clear coat (clearcoat 1)',
    ],
    timesPi: [false, true, true, true],
    scaleY: 1,
    distance: 9,
  };
}

function workflow(v: Values): Section {
  const left = new MeshStandardMaterial(standard(v));
  const p = phong(v);
  const right = v.follow ? toPhongModel(left, { brdf: 'three' }) : new PhongModelMaterial({ brdf: 'three', diffuse: p.color, specular: p.specular, shininess: p.shininess });
  const said = `c_d #${right.diffuse.getHexString()}, c_s #${right.specular.getHexString()}, p ${right.shininess.toFixed(0)}`;
  return {
    materials: [left, right],
    labels: [
      `MeshStandardMaterial — metalness ${(v.metalness as number).toFixed(2)}, roughness ${(v.roughness as number).toFixed(2)}`,
      `ours, brdf 'three' — ${v.follow ? 'from them by toPhongModel: ' : ''}${said}`,
    ],
    timesPi: [true, true],
    scaleY: 1,
    distance: 5.4,
  };
}

function normals(v: Values): Section {
  return {
    materials: [normalsMaterial('normal matrix', v.color as Color), normalsMaterial('model-view matrix', v.color as Color)],
    labels: ['normals × normalMatrix (the inverse transpose): right', 'normals × mat3(modelViewMatrix): wrong under a stretch'],
    timesPi: [false, false],
    scaleY: v.stretch as number,
    distance: 5.4,
  };
}

/** The materials of the section the page's state asks for (new ones: the caller disposes the old). */
export function buildSection(v: Values): Section {
  if (v.section === 'workflow') return workflow(v);
  if (v.section === 'normals') return normals(v);
  return fourMaterials(v);
}

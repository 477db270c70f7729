import type { Material, Mesh, Object3D } from 'three';
import { PhongModelMaterial } from '../PhongModelMaterial';
import { phongParametersOf } from './phongParameters';

export interface ToPhongModelOptions {
  /** 'three' (the default): MeshPhongMaterial's exact maths, what the conversion is made for; 'classic': the lecture's. */
  brdf?: 'classic' | 'three';
  /** Dispose the source material once converted (its textures are shared, so they are not disposed). */
  dispose?: boolean;
}

type PhongModelArgument = ConstructorParameters<typeof PhongModelMaterial>[0];

/** A PhongModelMaterial that reproduces `material` (see phongParametersOf for how, and which types). */
export function toPhongModel(material: Material, options: ToPhongModelOptions = {}): PhongModelMaterial {
  const parameters = { brdf: options.brdf ?? 'three', ...phongParametersOf(material) };
  // The parameters are MeshPhongMaterial's, which PhongModelMaterial takes by contract; its
  // option type is written from its own schema, so the record is cast to it here.
  const converted = new PhongModelMaterial(parameters as unknown as PhongModelArgument);
  if (options.dispose) material.dispose();
  return converted;
}

/**
 * Replaces the material of every Mesh under `root` (root included; material arrays too)
 * with its PhongModelMaterial. Each distinct source material is converted once, so meshes
 * that shared one share its conversion. Every material is converted before any mesh is
 * changed: an unsupported one throws and leaves the tree as it was (nothing disposed).
 * Materials that already are PhongModelMaterials are left alone. Returns how many
 * materials were converted.
 */
export function convertToPhongModel(root: Object3D, options: ToPhongModelOptions = {}): number {
  const meshes: Mesh[] = [];
  root.traverse((object) => {
    if ((object as Mesh).isMesh) meshes.push(object as Mesh);
  });
  const converted = new Map<Material, Material>();
  for (const mesh of meshes) {
    for (const material of materialsOf(mesh)) {
      if (!converted.has(material) && !isPhongModel(material)) converted.set(material, toPhongModel(material, { brdf: options.brdf }));
    }
  }
  const swap = (material: Material) => converted.get(material) ?? material;
  for (const mesh of meshes) mesh.material = Array.isArray(mesh.material) ? mesh.material.map(swap) : swap(mesh.material);
  if (options.dispose) for (const source of converted.keys()) source.dispose();
  return converted.size;
}

function materialsOf(mesh: Mesh): Material[] {
  return Array.isArray(mesh.material) ? mesh.material : [mesh.material];
}

function isPhongModel(material: Material): boolean {
  return (material as Partial<PhongModelMaterial>).isPhongModelMaterial === true;
}

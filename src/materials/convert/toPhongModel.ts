import type { Material, Object3D } from 'three';
import { PhongModelMaterial } from '../PhongModelMaterial';
import { convertTree, phongModelOptionsOf, type ConvertTarget, type ToPhongModelOptions } from './convertTree';

export type { ToPhongModelOptions };

type PhongModelArgument = ConstructorParameters<typeof PhongModelMaterial>[0];

/** A PhongModelMaterial that reproduces `material` (see phongParametersOf for how, and which types). */
export function toPhongModel(material: Material, options: ToPhongModelOptions = {}): PhongModelMaterial {
  // The parameters are MeshPhongMaterial's, which PhongModelMaterial takes by contract; its
  // option type is written from its own schema, so the record is cast to it here.
  const converted = new PhongModelMaterial(phongModelOptionsOf(material, options) as unknown as PhongModelArgument);
  if (options.dispose) material.dispose();
  return converted;
}

const TARGET: ConvertTarget = {
  make: toPhongModel,
  isTarget: (material) => (material as Partial<PhongModelMaterial>).isPhongModelMaterial === true,
};

/**
 * Replaces the material of every Mesh under `root` with its PhongModelMaterial (see
 * convertTree: each distinct material once, sharing kept, all or nothing, a Scene root's
 * environment used). Materials that already are PhongModelMaterials are left alone.
 * Returns how many materials were converted.
 */
export function convertToPhongModel(root: Object3D, options: ToPhongModelOptions = {}): number {
  return convertTree(root, options, TARGET);
}

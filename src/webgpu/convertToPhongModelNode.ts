// The converter's node-material target: three's materials → PhongModelNodeMaterial, for
// WebGPURenderer. The mapping and the walk are the WebGL converter's (src/materials/convert/
// convertTree.ts); only the class constructed differs, so both targets draw the same picture.
import type { Material, Object3D } from 'three';
import { convertTree, phongModelOptionsOf, type ConvertTarget, type ToPhongModelOptions } from '../materials/convert/convertTree';
import { PhongModelNodeMaterial, type PhongModelOptions } from './PhongModelNodeMaterial';

export type { ToPhongModelOptions };

/** A PhongModelNodeMaterial that reproduces `material`, as toPhongModel's PhongModelMaterial does (phongParametersOf). */
export function toPhongModelNode(material: Material, options: ToPhongModelOptions = {}): PhongModelNodeMaterial {
  // MeshPhongMaterial's parameters, which the node class takes by the same contract as PhongModelMaterial.
  const converted = new PhongModelNodeMaterial(phongModelOptionsOf(material, options) as unknown as PhongModelOptions);
  if (options.dispose) material.dispose();
  return converted;
}

const TARGET: ConvertTarget = {
  make: toPhongModelNode,
  isTarget: (material) => (material as Partial<PhongModelNodeMaterial>).isPhongModelNodeMaterial === true,
};

/**
 * convertToPhongModel for WebGPURenderer: every Mesh's material under `root` becomes its
 * PhongModelNodeMaterial, with the same rules (each distinct material once, sharing kept, an
 * unsupported type throws before any mesh changes, a Scene root's environment used).
 * PhongModelNodeMaterials are left alone. Returns how many materials were converted.
 */
export function convertToPhongModelNode(root: Object3D, options: ToPhongModelOptions = {}): number {
  return convertTree(root, options, TARGET);
}

// The converter's target-free half, shared by convertToPhongModel (PhongModelMaterial, WebGL) and
// convertToPhongModelNode (PhongModelNodeMaterial, shading-lab/webgpu): the options, the
// "three material → options" mapping and the walk over a tree. It imports no material class,
// so the WebGL entry and the node entry each pay only for their own target.
import type { Material, Mesh, Object3D, Scene } from 'three';
import { phongParametersOf, type PhongParameters, type SceneEnvironment } from './phongParameters';

export interface ToPhongModelOptions {
  /** 'three' (the default): MeshPhongMaterial's exact maths, what the conversion is made for; 'classic': the lecture's. */
  brdf?: 'classic' | 'three';
  /** Dispose the source material once converted (its textures are shared, so they are not disposed). */
  dispose?: boolean;
  /**
   * The scene's environment, which a MeshStandardMaterial without an envMap reflects: a
   * metal's reflection of a cube map becomes the converted material's envMap (see
   * phongParametersOf, standardEnv).
   * convertToPhongModel takes it from its root when that is a Scene and this is not given.
   */
  environment?: SceneEnvironment;
}

/** The options both targets are constructed with: brdf (default 'three') and phongParametersOf's parameters. */
export function phongModelOptionsOf(material: Material, options: ToPhongModelOptions = {}): PhongParameters {
  return { brdf: options.brdf ?? 'three', ...phongParametersOf(material, options.environment) };
}

/** One target of the converter: how to make a converted material, and which materials already are one. */
export interface ConvertTarget {
  make(material: Material, options: ToPhongModelOptions): Material;
  isTarget(material: Material): boolean;
}

/**
 * Replaces the material of every Mesh under `root` (root included; material arrays too)
 * with target.make of it. Each distinct source material is converted once, so meshes that
 * shared one share its conversion. Every material is converted before any mesh is changed:
 * an unsupported one throws and leaves the tree as it was (nothing disposed). Materials the
 * target already made are left alone. A Scene root's environment (scene.environment, its
 * intensity and rotation, as they are now) is the one its standard materials are converted
 * under, unless options.environment is given. Returns how many materials were converted.
 */
export function convertTree(root: Object3D, options: ToPhongModelOptions, target: ConvertTarget): number {
  const meshes: Mesh[] = [];
  root.traverse((object) => {
    if ((object as Mesh).isMesh) meshes.push(object as Mesh);
  });
  const environment = options.environment ?? environmentOf(root);
  const converted = new Map<Material, Material>();
  for (const mesh of meshes) {
    for (const material of materialsOf(mesh)) {
      if (!converted.has(material) && !target.isTarget(material)) converted.set(material, target.make(material, { brdf: options.brdf, environment }));
    }
  }
  const swap = (material: Material) => converted.get(material) ?? material;
  for (const mesh of meshes) mesh.material = Array.isArray(mesh.material) ? mesh.material.map(swap) : swap(mesh.material);
  if (options.dispose) for (const source of converted.keys()) source.dispose();
  return converted.size;
}

function environmentOf(root: Object3D): SceneEnvironment | undefined {
  const scene = root as Scene;
  return scene.isScene ? { texture: scene.environment, intensity: scene.environmentIntensity, rotation: scene.environmentRotation } : undefined;
}

function materialsOf(mesh: Mesh): Material[] {
  return Array.isArray(mesh.material) ? mesh.material : [mesh.material];
}

import type { Material, Mesh, Object3D, Scene } from 'three';
import { PhongModelMaterial } from '../PhongModelMaterial';
import { phongParametersOf, type SceneEnvironment } from './phongParameters';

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

type PhongModelArgument = ConstructorParameters<typeof PhongModelMaterial>[0];

/** A PhongModelMaterial that reproduces `material` (see phongParametersOf for how, and which types). */
export function toPhongModel(material: Material, options: ToPhongModelOptions = {}): PhongModelMaterial {
  const parameters = { brdf: options.brdf ?? 'three', ...phongParametersOf(material, options.environment) };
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
 * Materials that already are PhongModelMaterials are left alone. A Scene root's
 * environment (scene.environment, its intensity and rotation, as they are now) is the one
 * its standard materials are converted under, unless options.environment is given. Returns
 * how many materials were converted.
 */
export function convertToPhongModel(root: Object3D, options: ToPhongModelOptions = {}): number {
  const meshes: Mesh[] = [];
  root.traverse((object) => {
    if ((object as Mesh).isMesh) meshes.push(object as Mesh);
  });
  const environment = options.environment ?? environmentOf(root);
  const converted = new Map<Material, Material>();
  for (const mesh of meshes) {
    for (const material of materialsOf(mesh)) {
      if (!converted.has(material) && !isPhongModel(material)) converted.set(material, toPhongModel(material, { brdf: options.brdf, environment }));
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

function isPhongModel(material: Material): boolean {
  return (material as Partial<PhongModelMaterial>).isPhongModelMaterial === true;
}

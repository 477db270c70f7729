// A GLSL material of ours handed to WebGPURenderer: what the user is told.
import { Mesh, PerspectiveCamera, Scene, SphereGeometry, type Material } from 'three';
import { PatternMaterial } from '../../../../src/materials/PatternMaterial';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { TextureMaterial } from '../../../../src/materials/TextureMaterial';
import { gpuRenderer, type Backend } from '../gpu';

const MATERIALS: Record<string, () => Material> = {
  PhongModelMaterial: () => new PhongModelMaterial(),
  PatternMaterial: () => new PatternMaterial(),
  TextureMaterial: () => new TextureMaterial(),
};

/** The error render() throws (or null when it draws), and the console errors three logged. */
export async function renderGlslMaterial(args: { backend: Backend; material: string }): Promise<{ thrown: string | null }> {
  const r = await gpuRenderer(args.backend, 32, 32);
  const material = MATERIALS[args.material]();
  const scene = new Scene().add(new Mesh(new SphereGeometry(1, 8, 6), material));
  const camera = new PerspectiveCamera(45, 1, 0.1, 10);
  camera.position.z = 3;
  let thrown: string | null = null;
  try {
    r.render(scene, camera);
  } catch (e) {
    thrown = e instanceof Error ? e.message : String(e);
  }
  material.dispose();
  return { thrown };
}

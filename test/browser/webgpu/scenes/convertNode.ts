// The converter's node target (src/webgpu/convertToPhongModelNode.ts) against its WebGL target:
// the same three scene converted by convertToPhongModel and drawn by WebGLRenderer, and converted
// by convertToPhongModelNode and drawn by WebGPURenderer on a backend. Scenes: four spheres
// (MeshStandardMaterial plastic and metal, MeshPhongMaterial with a map, MeshLambertMaterial) and
// the Draco models of @pmndrs/assets (tools/page/models.ts, as the WebGL converter's tests load
// them; nothing from the network).
// Called from test/browser/webgpu.convert.test.ts.
import {
  Color, CubeTexture, Group, Mesh, MeshLambertMaterial, MeshNormalMaterial, MeshPhongMaterial, MeshStandardMaterial, PerspectiveCamera, PointLight, Scene, SphereGeometry, Vector3, type Material, type Object3D,
} from 'three';
import { convertToPhongModel } from '../../../../src/materials/convert/toPhongModel';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { convertToPhongModelNode } from '../../../../src/webgpu/convertToPhongModelNode';
import { makeTexture } from '../../../../tools/page/lightingScene';
import { renderer, renderPixels } from '../../../../tools/page/gl';
import { cubeSky, framedModel, modelGltf } from '../../../../tools/page/models';
import { gpuRenderer, type Backend } from '../gpu';
import { renderCanvas } from '../readCanvas';

const SIZE = 192;
const BACKGROUND = new Color(1, 0, 1);
/** The four spheres, each source material made fresh (textures too) so that each renderer converts its own. */
function spheres(): Object3D {
  const map = makeTexture();
  const materials: Material[] = [
    new MeshStandardMaterial({ name: 'plastic', color: 0xc8743a, roughness: 0.45, metalness: 0 }),
    new MeshStandardMaterial({ name: 'metal', color: 0xd0d4e0, roughness: 0.3, metalness: 1, emissive: 0x050302 }),
    new MeshPhongMaterial({ name: 'phong', color: 0xffffff, map, specular: 0x666666, shininess: 60 }),
    new MeshLambertMaterial({ name: 'lambert', color: 0x55aa66, emissive: 0x101010 }),
  ];
  const geometry = new SphereGeometry(0.45, 64, 40);
  const group = new Group();
  materials.forEach((material, i) => {
    const mesh = new Mesh(geometry, material);
    // Apart, so that no sphere's edge crosses another in the view: touching there (spacing 1,
    // radius 0.48), native WebGPU rasterised 5 edge pixels to the other sphere or the background.
    mesh.position.set(((i % 2) - 0.5) * 1.25, (0.5 - Math.floor(i / 2)) * 1.25, 0);
    group.add(mesh);
  });
  return group;
}

async function rootOf(name: string): Promise<Object3D> {
  if (name === 'spheres') return spheres();
  return (await modelGltf(name.replace(/Sky$/, ''))).scene.clone();
}

/**
 * A cube-map sky made here, 16² texels a face, sRGB: blue above, dark ground, a warm glow
 * towards +x. What a metal under scene.environment reflects once converted (standardEnv).
 */
function skyTexture(): CubeTexture {
  return cubeSky(16, (dx, dy, dz) => {
    const up = dy / Math.hypot(dx, dy, dz);
    const glow = Math.max(0, dx / Math.hypot(dx, dy, dz)) ** 6 * 120;
    return up <= 0 ? [40, 34, 28] : [Math.min(255, 90 + 120 * up + glow), Math.min(255, 140 + 80 * up + glow), 235];
  });
}

/** A scene named '…Sky' lies under scene.environment = skyTexture() at intensity 0.8. */
function withSky(scene: Scene, name: string): void {
  if (!name.endsWith('Sky')) return;
  scene.environment = skyTexture();
  scene.environmentIntensity = 0.8;
}

function reflections(root: Object3D, scene: Scene): boolean[] {
  const out: boolean[] = [];
  root.traverse((o) => void ((o as Mesh).isMesh && out.push(!!scene.environment && ((o as Mesh).material as { envMap?: unknown }).envMap === scene.environment)));
  return out;
}

/** A fixed view framing the root, a sun, a point light and an ambient light. */
function framed(root: Object3D): { scene: Scene; camera: PerspectiveCamera } {
  const { scene, camera, sphere } = framedModel(root, BACKGROUND, (distance) => distance * 0.05);
  const point = new PointLight(0x88aaff, 4, 0, 2);
  point.position.copy(sphere.center).addScaledVector(new Vector3(-1.5, 0.4, 1), sphere.radius * 1.5);
  scene.add(point);
  return { scene, camera };
}

function typesUnder(root: Object3D): string[] {
  const types = new Set<string>();
  root.traverse((o) => {
    const m = (o as Mesh).material;
    if ((o as Mesh).isMesh) for (const x of Array.isArray(m) ? m : [m]) types.add(x.type);
  });
  return [...types].sort();
}

/**
 * The scene `name` converted by convertToPhongModel, drawn by WebGLRenderer; and a fresh copy
 * converted by convertToPhongModelNode, drawn by WebGPURenderer on `backend`.
 */
export async function convertNodePair(args: { name: string; backend: Backend }) {
  const glRoot = await rootOf(args.name);
  const sourceTypes = typesUnder(glRoot);
  const gl = framed(glRoot);
  withSky(gl.scene, args.name);
  const glCount = convertToPhongModel(gl.scene);
  const webgl = renderPixels(renderer(SIZE, SIZE), gl.scene, gl.camera);

  const gpuRoot = await rootOf(args.name);
  const gpu = framed(gpuRoot);
  withSky(gpu.scene, args.name);
  const nodeCount = convertToPhongModelNode(gpu.scene);
  const again = convertToPhongModelNode(gpu.scene);
  const node = renderCanvas(await gpuRenderer(args.backend, SIZE, SIZE), gpu.scene, gpu.camera);
  return { webgl, node, sourceTypes, glTypes: typesUnder(glRoot), nodeTypes: typesUnder(gpuRoot), glCount, nodeCount, again, reflects: { webgl: reflections(glRoot, gl.scene), node: reflections(gpuRoot, gpu.scene) }, background: [255, 0, 255] };
}

/**
 * Sharing and all-or-nothing: two meshes sharing a standard material and one Phong mesh, plus
 * (when `bad`) a MeshNormalMaterial, which neither target converts. Each converter's error
 * (or none), and what the meshes hold afterwards.
 */
export function convertNodeStructure(args: { bad: boolean }) {
  const attempt = (convert: (root: Object3D) => number) => {
    const shared = new MeshStandardMaterial({ color: 0x336699, roughness: 0.5 });
    const root = new Group();
    const geometry = new SphereGeometry(1, 8, 6);
    root.add(new Mesh(geometry, shared), new Mesh(geometry, shared), new Mesh(geometry, new MeshPhongMaterial({ shininess: 12 })));
    if (args.bad) root.add(new Mesh(geometry, new MeshNormalMaterial()));
    const before = root.children.map((m) => (m as Mesh).material);
    let error: string | null = null;
    let count = -1;
    try {
      count = convert(root);
    } catch (e) {
      error = (e as Error).message;
    }
    const after = root.children.map((m) => (m as Mesh).material as Material);
    return {
      error,
      count,
      untouched: after.every((m, i) => m === before[i]),
      types: after.map((m) => m.type),
      sharedKept: after[0] === after[1] && after[0] !== after[2],
    };
  };
  return { webgl: attempt((root) => convertToPhongModel(root)), node: attempt((root) => convertToPhongModelNode(root)) };
}

/** convertToPhongModelNode on a tree holding a (WebGL) PhongModelMaterial: its error, or null. */
export function convertNodeOfWebGLClass() {
  const root = new Group().add(new Mesh(new SphereGeometry(1, 8, 6), new PhongModelMaterial({ shininess: 12 })));
  try {
    convertToPhongModelNode(root);
    return null;
  } catch (e) {
    return (e as Error).message;
  }
}

// The converter's node target (src/webgpu/convertToPhongModelNode.ts) against its WebGL target:
// the same three scene converted by convertToPhongModel and drawn by WebGLRenderer, and converted
// by convertToPhongModelNode and drawn by WebGPURenderer on a backend. Scenes: four spheres
// (MeshStandardMaterial plastic and metal, MeshPhongMaterial with a map, MeshLambertMaterial) and
// the Draco models of @pmndrs/assets, loaded here by three's GLTFLoader + DRACOLoader (as
// test/browser/page/scenes/convertModels.ts does; nothing from the network).
// Called from test/browser/webgpu.convert.test.ts.
import {
  AmbientLight, Box3, Color, CubeReflectionMapping, CubeTexture, DataTexture, DirectionalLight, LinearFilter, RGBAFormat, SRGBColorSpace, UnsignedByteType, Group, Mesh, MeshLambertMaterial, MeshNormalMaterial, MeshPhongMaterial,
  MeshStandardMaterial, PerspectiveCamera, PointLight, Scene, Sphere, SphereGeometry, Vector3, type Material, type Object3D,
} from 'three';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { GLTFLoader, type GLTF } from 'three/addons/loaders/GLTFLoader.js';
import { convertToPhongModel } from '../../../../src/materials/convert/toPhongModel';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { convertToPhongModelNode } from '../../../../src/webgpu/convertToPhongModelNode';
import { makeTexture } from '../../../../tools/page/lightingScene';
import { renderer, renderPixels } from '../../../../tools/page/gl';
import { gpuRenderer, type Backend } from '../gpu';
import { renderCanvas } from '../readCanvas';

const SIZE = 192;
const BACKGROUND = new Color(1, 0, 1);
const DRACO_PATH = '/node_modules/three/examples/jsm/libs/draco/';
const GLBS: Record<string, () => Promise<{ default: string }>> = {
  pmndrs: () => import('@pmndrs/assets/models/pmndrs.glb.js'),
  bunny: () => import('@pmndrs/assets/models/bunny.glb.js'),
  suzi: () => import('@pmndrs/assets/models/suzi.glb.js'),
};
const gltfs = new Map<string, Promise<GLTF>>();

function gltfOf(name: string): Promise<GLTF> {
  let p = gltfs.get(name);
  if (!p) {
    const load = GLBS[name];
    if (!load) throw new Error(`no model "${name}"; models: ${Object.keys(GLBS).join(', ')}`);
    const draco = new DRACOLoader().setDecoderPath(DRACO_PATH);
    const loader = new GLTFLoader().setDRACOLoader(draco);
    p = load().then((m) => {
      const binary = atob(m.default.slice(m.default.indexOf(',') + 1));
      const bytes = Uint8Array.from(binary, (c) => c.charCodeAt(0));
      return loader.parseAsync(bytes.buffer, '');
    });
    gltfs.set(name, p);
  }
  return p;
}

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
  return (await gltfOf(name.replace(/Sky$/, ''))).scene.clone();
}

/**
 * A cube-map sky made here, 16² texels a face, sRGB: blue above, dark ground, a warm glow
 * towards +x. What a metal under scene.environment reflects once converted (standardEnv).
 */
function skyTexture(): CubeTexture {
  const size = 16;
  // Face order px, nx, py, ny, pz, nz; (a, b) in [−1, 1] across the face.
  const faces: ((a: number, b: number) => [number, number, number])[] = [
    (a, b) => [1, -b, -a], (a, b) => [-1, -b, a], (a, b) => [a, 1, b], (a, b) => [a, -1, -b], (a, b) => [a, -b, 1], (a, b) => [-a, -b, -1],
  ];
  const images = faces.map((direction) => {
    const data = new Uint8Array(size * size * 4);
    for (let y = 0; y < size; y++) {
      for (let x = 0; x < size; x++) {
        const [dx, dy, dz] = direction(((x + 0.5) / size) * 2 - 1, ((y + 0.5) / size) * 2 - 1);
        const up = dy / Math.hypot(dx, dy, dz);
        const glow = Math.max(0, dx / Math.hypot(dx, dy, dz)) ** 6 * 120;
        data.set(up <= 0 ? [40, 34, 28, 255] : [Math.min(255, 90 + 120 * up + glow), Math.min(255, 140 + 80 * up + glow), 235, 255], (y * size + x) * 4);
      }
    }
    const face = new DataTexture(data, size, size, RGBAFormat, UnsignedByteType);
    face.needsUpdate = true;
    return face;
  });
  const texture = new CubeTexture(images as never, CubeReflectionMapping);
  texture.format = RGBAFormat;
  texture.type = UnsignedByteType;
  texture.colorSpace = SRGBColorSpace;
  texture.magFilter = texture.minFilter = LinearFilter;
  texture.generateMipmaps = false;
  texture.needsUpdate = true;
  return texture;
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
  const scene = new Scene();
  scene.background = BACKGROUND;
  scene.add(root);
  root.updateMatrixWorld(true);
  const sphere = new Box3().setFromObject(root).getBoundingSphere(new Sphere());
  const fov = 35;
  const distance = (sphere.radius / Math.sin(((fov / 2) * Math.PI) / 180)) * 1.05;
  const camera = new PerspectiveCamera(fov, 1, distance * 0.05, distance + 2 * sphere.radius);
  camera.position.copy(sphere.center).addScaledVector(new Vector3(0.45, 0.35, 1).normalize(), distance);
  camera.lookAt(sphere.center);
  camera.updateMatrixWorld(true);
  const sun = new DirectionalLight(0xffffff, 2.5);
  sun.position.copy(sphere.center).addScaledVector(new Vector3(1.2, 1.6, 1.4), sphere.radius * 3);
  sun.target.position.copy(sphere.center);
  const point = new PointLight(0x88aaff, 4, 0, 2);
  point.position.copy(sphere.center).addScaledVector(new Vector3(-1.5, 0.4, 1), sphere.radius * 1.5);
  scene.add(sun, sun.target, point, new AmbientLight(0xffffff, 0.35));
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

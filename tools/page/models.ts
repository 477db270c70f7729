// What the converter's pages share (test/browser/page/scenes/convertModels.ts for WebGL,
// test/browser/webgpu/scenes/convertNode.ts for the node target): the models of @pmndrs/assets
// decoded by three's GLTFLoader + DRACOLoader (the decoder served from three's own package,
// nothing from the network), a cube-map sky made in the page, and a fixed framing of a model.
import { AmbientLight, Box3, CubeReflectionMapping, CubeTexture, DataTexture, DirectionalLight, LinearFilter, PerspectiveCamera, RGBAFormat, Scene, Sphere, SRGBColorSpace, UnsignedByteType, Vector3, type Color, type Object3D } from 'three';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { GLTFLoader, type GLTF } from 'three/addons/loaders/GLTFLoader.js';

const DRACO_PATH = '/node_modules/three/examples/jsm/libs/draco/';
/** The package's three models (all it ships), as Vite serves them: data URIs. */
const GLBS: Record<string, () => Promise<{ default: string }>> = {
  pmndrs: () => import('@pmndrs/assets/models/pmndrs.glb.js'),
  bunny: () => import('@pmndrs/assets/models/bunny.glb.js'),
  suzi: () => import('@pmndrs/assets/models/suzi.glb.js'),
};

let loader: GLTFLoader | null = null;
const gltfs = new Map<string, Promise<GLTF>>();

function dataUriBuffer(uri: string): ArrayBuffer {
  const binary = atob(uri.slice(uri.indexOf(',') + 1));
  return Uint8Array.from(binary, (c) => c.charCodeAt(0)).buffer;
}

/** A model of @pmndrs/assets by name (pmndrs, bunny, suzi), decoded once per page; it resolves once its textures are loaded too. */
export function modelGltf(name: string): Promise<GLTF> {
  let p = gltfs.get(name);
  if (!p) {
    const load = GLBS[name];
    if (!load) throw new Error(`no model "${name}"; models: ${Object.keys(GLBS).join(', ')}`);
    loader ??= new GLTFLoader().setDRACOLoader(new DRACOLoader().setDecoderPath(DRACO_PATH));
    const gltf = loader;
    p = load().then((m) => gltf.parseAsync(dataUriBuffer(m.default), ''));
    gltfs.set(name, p);
  }
  return p;
}

/**
 * A cube-map sky of `size`² texels a face, sRGB, linear filtering, no mipmaps: `colour` of a
 * direction (not normalised) gives its texel's 8-bit RGB.
 */
export function cubeSky(size: number, colour: (x: number, y: number, z: number) => [number, number, number], name = 'sky (made in the page)'): CubeTexture {
  // Face order px, nx, py, ny, pz, nz; (a, b) in [−1, 1] across the face.
  const faces: ((a: number, b: number) => [number, number, number])[] = [
    (a, b) => [1, -b, -a], (a, b) => [-1, -b, a], (a, b) => [a, 1, b], (a, b) => [a, -1, -b], (a, b) => [a, -b, 1], (a, b) => [-a, -b, -1],
  ];
  const images = faces.map((direction) => {
    const data = new Uint8Array(size * size * 4);
    for (let y = 0; y < size; y++) {
      for (let x = 0; x < size; x++) {
        const [dx, dy, dz] = direction(((x + 0.5) / size) * 2 - 1, ((y + 0.5) / size) * 2 - 1);
        data.set([...colour(dx, dy, dz), 255], (y * size + x) * 4);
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
  texture.name = name;
  texture.needsUpdate = true;
  return texture;
}

/**
 * A fixed view framing `root` (35°, from front right above, its bounding sphere filling the
 * view), a sun and an ambient light, on `background`. `near` is the camera's near plane for the
 * view's distance and the sphere's radius.
 */
export function framedModel(root: Object3D, background: Color, near: (distance: number, radius: number) => number): { scene: Scene; camera: PerspectiveCamera; sphere: Sphere } {
  const scene = new Scene();
  scene.background = background;
  scene.add(root);
  root.updateMatrixWorld(true);
  const sphere = new Box3().setFromObject(root).getBoundingSphere(new Sphere());
  const fov = 35;
  const distance = (sphere.radius / Math.sin(((fov / 2) * Math.PI) / 180)) * 1.05;
  const camera = new PerspectiveCamera(fov, 1, near(distance, sphere.radius), distance + 2 * sphere.radius);
  camera.position.copy(sphere.center).addScaledVector(new Vector3(0.45, 0.35, 1).normalize(), distance);
  camera.lookAt(sphere.center);
  camera.updateMatrixWorld(true);
  const sun = new DirectionalLight(0xffffff, 2.5);
  sun.position.copy(sphere.center).addScaledVector(new Vector3(1.2, 1.6, 1.4), sphere.radius * 3);
  sun.target.position.copy(sphere.center);
  scene.add(sun, sun.target, new AmbientLight(0xffffff, 0.35));
  return { scene, camera, sphere };
}

import { Box3, FrontSide, Group, Vector3, type Mesh, type MeshStandardMaterial, type Object3D } from 'three';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { GLTFLoader, type GLTF } from 'three/addons/loaders/GLTFLoader.js';
// The Draco decoder from three's own package, as files Vite serves in dev and copies into
// the built lab (hashed names under assets/): nothing comes from the network.
import decoderJs from 'three/examples/jsm/libs/draco/gltf/draco_wasm_wrapper.js?url';
import decoderWasm from 'three/examples/jsm/libs/draco/gltf/draco_decoder.wasm?url';

/** A CC0 model of @pmndrs/assets (base64 GLB modules, Draco-compressed) and where it stands. */
interface ModelSpec {
  name: string;
  load: () => Promise<{ default: string }>;
  /** Height it is scaled to, and its place on the ground (x, z) and turn (radians about y). */
  height: number;
  at: [number, number];
  turn: number;
  /** Changes to the loader's material, made once, before any conversion. */
  dress?: (m: MeshStandardMaterial) => void;
}

const MODELS: ModelSpec[] = [
  // suzi's glTF material is empty (glTF's defaults: metallic 1, rough 1 — black without an
  // environment map): made an amber, a quarter metal, fairly smooth (shininess ≈ 90 converted).
  {
    name: 'suzi',
    load: () => import('@pmndrs/assets/models/suzi.glb.js'),
    height: 1.25,
    at: [0.15, 0.25],
    turn: -0.15,
    dress: (m) => (m.color.setRGB(0.95, 0.5, 0.16), (m.metalness = 0.25), (m.roughness = 0.38)),
  },
  // bunny's glTF says alphaMode BLEND, double-sided, with alpha 1: nothing to blend. Its mesh
  // has back faces just behind its front ones: drawn double-sided they z-fight (jagged patches
  // under side lights). Left transparent and double-sided, three
  // would also draw it in two passes that set needsUpdate every frame, and each light setup
  // would then cost a program on either side (every three program's cache key, a
  // ShaderMaterial's too, holds the light counts). So: opaque, front faces.
  {
    name: 'bunny',
    load: () => import('@pmndrs/assets/models/bunny.glb.js'),
    height: 1.5,
    at: [-2.1, -0.2],
    turn: 0.5,
    dress: (m) => void ((m.transparent = false), (m.side = FrontSide)),
  },
  { name: 'pmndrs', load: () => import('@pmndrs/assets/models/pmndrs.glb.js'), height: 1.6, at: [2.5, -1.3], turn: -0.5 },
];

let loader: GLTFLoader | null = null;
const cache = new Map<string, Promise<GLTF>>();

function gltfLoader(): GLTFLoader {
  if (loader) return loader;
  const draco = new DRACOLoader();
  draco.setDecoderPath({ js: decoderJs, wasm: decoderWasm });
  loader = new GLTFLoader().setDRACOLoader(draco);
  return loader;
}

/** Decoded once per page load; every mount gets clones (geometry and the loader's materials are shared). */
function loadGltf(spec: ModelSpec): Promise<GLTF> {
  let p = cache.get(spec.name);
  if (!p) {
    p = spec
      .load()
      .then((m) => gltfLoader().parseAsync(dataUriBuffer(m.default), ''))
      .then((gltf) => {
        gltf.scene.traverse((o) => {
          if (!(o as Mesh).isMesh) return;
          spec.dress?.((o as Mesh).material as MeshStandardMaterial);
        });
        return gltf;
      });
    p.catch(() => cache.delete(spec.name));
    cache.set(spec.name, p);
  }
  return p;
}

function dataUriBuffer(uri: string): ArrayBuffer {
  const bytes = Uint8Array.from(atob(uri.slice(uri.indexOf(',') + 1)), (c) => c.charCodeAt(0));
  return bytes.buffer;
}

/** Scales a model to its height, stands it on y = 0 at its place, and lets it cast and take shadows. */
function place(root: Object3D, spec: ModelSpec): Group {
  const holder = new Group();
  holder.name = spec.name;
  const box = new Box3().setFromObject(root);
  const size = box.getSize(new Vector3());
  const s = spec.height / size.y;
  root.scale.setScalar(s);
  root.position.set(-(box.min.x + size.x / 2) * s, -box.min.y * s, -(box.min.z + size.z / 2) * s);
  holder.add(root);
  holder.position.set(spec.at[0], 0, spec.at[1]);
  holder.rotation.y = spec.turn;
  holder.traverse((o) => {
    o.castShadow = true;
    o.receiveShadow = true;
  });
  return holder;
}

export interface LoadedModels {
  models: Group[];
  /** One line per model that failed (the others still load). */
  problems: string[];
}

/** Loads every model; a model that fails is reported, not fatal. */
export async function loadModels(): Promise<LoadedModels> {
  const results = await Promise.allSettled(MODELS.map(loadGltf));
  const models: Group[] = [];
  const problems: string[] = [];
  results.forEach((r, i) => {
    if (r.status === 'fulfilled') models.push(place(r.value.scene.clone(), MODELS[i]));
    else problems.push(`Model "${MODELS[i].name}" did not load: ${(r.reason as Error)?.message ?? String(r.reason)}`);
  });
  return { models, problems };
}

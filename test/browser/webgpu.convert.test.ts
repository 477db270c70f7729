// The converter's node-material target: convertToPhongModelNode (shading-lab/webgpu) draws on
// WebGPURenderer, on both backends, the picture convertToPhongModel's PhongModelMaterials draw on
// WebGLRenderer: four spheres (MeshStandardMaterial plastic and metal, MeshPhongMaterial with a
// map, MeshLambertMaterial) and the Draco models pmndrs (textured) and suzi (a white metal, also
// under a cube-map scene.environment, which it reflects once converted) of @pmndrs/assets. The
// mapping is one (src/materials/convert/convertTree.ts), so the options are the same and the node
// class draws each of them: nothing is dropped, and the page logs no warning. Unsupported
// materials throw the WebGL converter's error and leave the tree as it was.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { assertWebGPU, decodePixels, type EncodedPixels, type HarnessPage } from './harness/page';
import { formatStats, pixelStats } from './lighting/pixelStats';
import { BACKENDS, openWebGPUHarness } from './webgpu/kit/harness';

let h: HarnessPage;
const warnings: string[] = [];
const errors: string[] = [];
beforeAll(async () => {
  h = await openWebGPUHarness();
  await assertWebGPU(h.page);
  h.page.on('console', (msg) => {
    if (msg.location().url.endsWith('/favicon.ico')) return;
    // Chromium's own driver notes ("GPU stall due to ReadPixels") are the readback's, not the materials'.
    if (msg.type() === 'warning' && !msg.text().includes('GL Driver Message')) warnings.push(msg.text());
    if (msg.type() === 'error') errors.push(msg.text());
  });
  h.page.on('pageerror', (e) => errors.push(e.message));
});
afterAll(async () => h?.close());

interface Pair {
  webgl: EncodedPixels;
  node: EncodedPixels;
  sourceTypes: string[];
  glTypes: string[];
  nodeTypes: string[];
  glCount: number;
  nodeCount: number;
  again: number;
  reflects: { webgl: boolean[]; node: boolean[] };
  background: [number, number, number];
}

const SCENES = {
  spheres: ['MeshLambertMaterial', 'MeshPhongMaterial', 'MeshStandardMaterial'],
  pmndrs: ['MeshStandardMaterial'],
  suzi: ['MeshStandardMaterial'],
  // suzi is glTF's default material, a white rough metal: converted, it reflects the sky (envMap, AddOperation)
  suziSky: ['MeshStandardMaterial'],
};

describe.each(BACKENDS)('convertToPhongModelNode on WebGPURenderer (%s backend) against convertToPhongModel on WebGLRenderer', (backend) => {
  it.each(Object.keys(SCENES))('%s: p99 ≤ 2/255, max ≤ 8/255, no warning', async (name) => {
    const out = await h.call<Pair>('convertNodePair', { name, backend });
    const s = pixelStats(decodePixels(out.webgl), decodePixels(out.node), { clear: out.background });
    console.log('FIGURE', backend, name, formatStats(s));
    expect(out.sourceTypes).toEqual(SCENES[name as keyof typeof SCENES]);
    expect(out.glTypes).toEqual(['PhongModelMaterial']);
    expect(out.nodeTypes).toEqual(['PhongModelNodeMaterial']);
    expect(out.nodeCount, 'as many conversions as the WebGL converter').toBe(out.glCount);
    expect(out.nodeCount).toBeGreaterThan(0);
    expect(out.again, 'PhongModelNodeMaterials are left alone').toBe(0);
    expect(out.reflects.node, 'the same meshes reflect scene.environment').toEqual(out.reflects.webgl);
    if (name.endsWith('Sky')) expect(out.reflects.node.every(Boolean), 'the metal reflects the sky').toBe(true);
    expect(s.coverage, 'the scene covers the frame').toBeGreaterThan(0.1);
    expect(s.p99, formatStats(s)).toBeLessThanOrEqual(2);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(8);
    expect(errors, 'page errors').toEqual([]);
    expect(warnings, 'no option dropped, nothing else warned').toEqual([]);
  });

  it('the sky is drawn: suzi converted under it is far from suzi converted without it', async () => {
    const sky = decodePixels((await h.call<Pair>('convertNodePair', { name: 'suziSky', backend })).node);
    const bare = decodePixels((await h.call<Pair>('convertNodePair', { name: 'suzi', backend })).node);
    const s = pixelStats(sky, bare, { clear: [255, 0, 255] });
    expect(s.max, formatStats(s)).toBeGreaterThan(24);
    // measured on both backends: max 134/255, 44% of the model's pixels over 8/255 (the ground below reflects dark)
    expect(s.fractionOver(8), formatStats(s)).toBeGreaterThan(0.25);
  });
});

interface Attempt {
  error: string | null;
  count: number;
  untouched: boolean;
  types: string[];
  sharedKept: boolean;
}

describe('convertToPhongModelNode keeps the WebGL converter’s rules', () => {
  it('converts each distinct material once and keeps sharing, as convertToPhongModel does', async () => {
    const { webgl, node } = await h.call<{ webgl: Attempt; node: Attempt }>('convertNodeStructure', { bad: false });
    expect(webgl.error).toBeNull();
    expect(node.error).toBeNull();
    expect(node.count).toBe(2);
    expect(node.count).toBe(webgl.count);
    expect(node.sharedKept).toBe(true);
    expect(webgl.sharedKept).toBe(true);
    expect(node.types).toEqual(['PhongModelNodeMaterial', 'PhongModelNodeMaterial', 'PhongModelNodeMaterial']);
  });

  it('an unsupported material throws the WebGL converter’s error, naming it and the supported types, and changes no mesh', async () => {
    const { webgl, node } = await h.call<{ webgl: Attempt; node: Attempt }>('convertNodeStructure', { bad: true });
    expect(webgl.error).toMatch(/cannot convert MeshNormalMaterial; supported: MeshStandardMaterial, .*MeshToonMaterial/);
    expect(node.error).toBe(webgl.error);
    expect(node.untouched, 'every mesh keeps its material').toBe(true);
    expect(webgl.untouched).toBe(true);
    expect(node.types).toEqual(['MeshStandardMaterial', 'MeshStandardMaterial', 'MeshPhongMaterial', 'MeshNormalMaterial']);
  });

  it('a WebGL PhongModelMaterial is not taken for a node one: it throws, naming its type', async () => {
    const error = await h.call<string | null>('convertNodeOfWebGLClass');
    expect(error).toMatch(/cannot convert PhongModelMaterial; supported: MeshStandardMaterial/);
  });
});

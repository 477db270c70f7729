import { ACESFilmicToneMapping, AgXToneMapping, AmbientLight, BatchedMesh, Bone, BufferAttribute, Color, Euler, HemisphereLight, InstancedMesh, LinearSRGBColorSpace, LinearToneMapping, Matrix4, Mesh, MeshBasicMaterial, MeshPhongMaterial, NeutralToneMapping, NoToneMapping, OrthographicCamera, PlaneGeometry, ReinhardToneMapping, Scene, SRGBColorSpace, type BufferGeometry, type Object3D, type ToneMapping, PointLight, Quaternion, Skeleton, SkinnedMesh, SpotLight, Vector3, type Material } from 'three';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { buildLightingScene, colorAttribute, makeTexture, type LightingSceneSpec } from '../../../../tools/page/lightingScene';
import { renderer, renderPixels } from '../../../../tools/page/gl';

function materialFor(spec: LightingSceneSpec): PhongModelMaterial {
  return new PhongModelMaterial({ ...spec.material, map: spec.texture ? makeTexture() : null, vertexColors: spec.vertexColors ?? false });
}

/** Renders a lighting scene with PhongModelMaterial; returns the pixels and the program count. */
export function renderLighting(spec: LightingSceneSpec) {
  const r = renderer(spec.size, spec.size);
  const material = materialFor(spec);
  const { scene, camera, mesh } = buildLightingScene(spec, material);
  const pixels = renderPixels(r, scene, camera);
  mesh.geometry.dispose();
  material.dispose();
  return { pixels, programs: r.info.programs?.length ?? 0 };
}

/**
 * Renders the same scene while lights are added, hidden, shown and removed, and reports
 * the renderer's program count after each step, for ours or for three's MeshPhongMaterial.
 */
export function programCountsUnderLightChanges(args: { spec: LightingSceneSpec; which: 'ours' | 'three' }) {
  const r = renderer(args.spec.size, args.spec.size);
  const material: Material = args.which === 'ours' ? materialFor(args.spec) : new MeshPhongMaterial({ color: 0xcc8844 });
  const { scene, camera, lights } = buildLightingScene(args.spec, material);
  const counts: Record<string, number> = {};
  const step = (name: string) => {
    r.render(scene, camera);
    counts[name] = r.info.programs?.length ?? 0;
  };
  step('start');
  lights[0].visible = false;
  step('hide first light');
  lights[0].visible = true;
  step('show it again');
  const point = new PointLight(0xff0000, 2);
  point.position.set(2, 0, 2);
  scene.add(point);
  step('add a point light');
  const spot = new SpotLight(0x00ff00, 3);
  spot.position.set(0, 3, 2);
  scene.add(spot, new HemisphereLight(0x8888ff, 0x442200, 0.5), new AmbientLight(0x202020));
  step('add spot, hemisphere, ambient');
  for (let i = 0; i < 5; i++) {
    const p = new PointLight(0xffffff, 0.3);
    p.position.set(Math.cos(i), 1, Math.sin(i));
    scene.add(p);
  }
  step('add five more point lights');
  scene.remove(point, spot);
  step('remove two lights');
  material.dispose();
  return counts;
}

/**
 * One material, one scene, its lights changed in place between frames (`steps` give each
 * light's visibility, intensity and position; kinds and order as in spec): the pixels of
 * every step, and of each step's scene rendered afresh with a new material.
 */
export function renderLightSteps(args: { spec: LightingSceneSpec; steps: LightingSceneSpec['lights'][] }) {
  const r = renderer(args.spec.size, args.spec.size);
  const material = materialFor(args.spec);
  const { scene, camera, mesh, lights } = buildLightingScene(args.spec, material);
  const inPlace = args.steps.map((step) => {
    step.forEach((s, i) => {
      lights[i].visible = s.visible ?? true;
      lights[i].intensity = s.intensity ?? 1;
      if (s.position) lights[i].position.fromArray(s.position);
    });
    scene.updateMatrixWorld(true);
    return renderPixels(r, scene, camera);
  });
  mesh.geometry.dispose();
  material.dispose();
  const fresh = args.steps.map((step) => renderLighting({ ...args.spec, lights: step }).pixels);
  return { inPlace, fresh };
}

/** The program count before and after a change that does need another program. */
export function programCountAfterModelChange(spec: LightingSceneSpec) {
  const r = renderer(spec.size, spec.size);
  const material = materialFor(spec);
  const { scene, camera } = buildLightingScene(spec, material);
  r.render(scene, camera);
  const before = r.info.programs?.length ?? 0;
  material.specularModel = material.specularModel === 'phong' ? 'blinn' : 'phong';
  material.shading = 'vertex';
  r.render(scene, camera);
  const after = r.info.programs?.length ?? 0;
  material.dispose();
  return { before, after };
}

/**
 * The same sphere drawn twice: by `instanced` (given the geometry, a material, the instance's
 * transform and colour), and as a plain Mesh with that transform and the colour folded into
 * c_d and c_a.
 */
function renderAgainstPlainMesh(
  spec: LightingSceneSpec,
  transform: Matrix4,
  tint: Color,
  instanced: (geometry: BufferGeometry, material: PhongModelMaterial, transform: Matrix4, tint: Color) => Object3D,
) {
  const r = renderer(spec.size, spec.size);
  const plain = new PhongModelMaterial({ ...spec.material });
  plain.diffuse.multiply(tint);
  plain.ambient?.multiply(tint); // null: the ambient colour is the (tinted) diffuse one
  const a = buildLightingScene(spec, plain);
  a.mesh.applyMatrix4(transform);
  const meshPixels = renderPixels(r, a.scene, a.camera);

  const material = new PhongModelMaterial({ ...spec.material });
  const b = buildLightingScene(spec, material);
  b.scene.remove(b.mesh);
  b.scene.add(instanced(b.mesh.geometry, material, transform, tint));
  return { meshPixels, otherPixels: renderPixels(r, b.scene, b.camera) };
}

/** An InstancedMesh whose one instance has a transform and a colour, against the plain Mesh. */
export function renderInstancedPair(spec: LightingSceneSpec) {
  const transform = new Matrix4().compose(new Vector3(0.2, -0.1, 0), new Quaternion().setFromEuler(new Euler(0.3, 0.5, 0)), new Vector3(0.9, 0.6, 0.8));
  const { meshPixels, otherPixels } = renderAgainstPlainMesh(spec, transform, new Color(0.4, 0.9, 0.6), (g, m, t, c) => {
    const im = new InstancedMesh(g, m, 1);
    im.setMatrixAt(0, t);
    im.setColorAt(0, c);
    return im;
  });
  return { meshPixels, instancedPixels: otherPixels };
}

/** A colour attribute with alpha (vertexAlphas in three) against the same colours without it. */
export function renderRgbaVertexColors(spec: LightingSceneSpec) {
  const r = renderer(spec.size, spec.size);
  const rgb = buildLightingScene({ ...spec, vertexColors: true }, new PhongModelMaterial({ ...spec.material, vertexColors: true }));
  const rgbPixels = renderPixels(r, rgb.scene, rgb.camera);
  const rgba = buildLightingScene({ ...spec, vertexColors: true }, new PhongModelMaterial({ ...spec.material, vertexColors: true }));
  const c = rgba.mesh.geometry.getAttribute('color');
  const four = new Float32Array(c.count * 4);
  for (let i = 0; i < c.count; i++) four.set([c.getX(i), c.getY(i), c.getZ(i), 1], i * 4);
  rgba.mesh.geometry.setAttribute('color', new BufferAttribute(four, 4));
  const rgbaPixels = renderPixels(r, rgba.scene, rgba.camera);
  return { rgbPixels, rgbaPixels };
}

/**
 * Deformers against plain transforms: a morph target (positions × 1.5, influence 1)
 * against a Mesh scaled 1.5, and a SkinnedMesh whose one bone moves (0.3, 0.2, 0) against
 * a Mesh moved there.
 */
export function renderDeformerPairs(spec: LightingSceneSpec) {
  const r = renderer(spec.size, spec.size);
  const draw = (setup: (mesh: Mesh) => Mesh) => {
    const material = new PhongModelMaterial({ ...spec.material });
    const s = buildLightingScene(spec, material);
    s.scene.remove(s.mesh);
    s.scene.add(setup(s.mesh as Mesh));
    const pixels = renderPixels(r, s.scene, s.camera);
    material.dispose();
    return pixels;
  };
  const scaled = draw((m) => {
    m.scale.setScalar(1.5);
    return m;
  });
  const morphed = draw((m) => {
    const g = m.geometry;
    const p = g.getAttribute('position');
    const target = new Float32Array(p.count * 3);
    for (let i = 0; i < p.count * 3; i++) target[i] = (p.array as Float32Array)[i] * 1.5;
    g.morphAttributes.position = [new BufferAttribute(target, 3)];
    g.morphAttributes.normal = [g.getAttribute('normal').clone()];
    const mm = new Mesh(g, m.material);
    mm.updateMorphTargets();
    mm.morphTargetInfluences![0] = 1;
    return mm;
  });
  const moved = draw((m) => {
    m.position.set(0.3, 0.2, 0);
    return m;
  });
  const skinned = draw((m) => {
    const g = m.geometry;
    const n = g.getAttribute('position').count;
    g.setAttribute('skinIndex', new BufferAttribute(new Uint16Array(n * 4), 4));
    const weights = new Float32Array(n * 4);
    for (let i = 0; i < n; i++) weights[i * 4] = 1;
    g.setAttribute('skinWeight', new BufferAttribute(weights, 4));
    const bone = new Bone();
    const sm = new SkinnedMesh(g, m.material);
    sm.add(bone);
    sm.bind(new Skeleton([bone]));
    bone.position.set(0.3, 0.2, 0);
    return sm;
  });
  return { scaled, morphed, moved, skinned };
}

/** A BatchedMesh with one instance (transform and colour) against the plain Mesh. */
/**
 * Morph-target colours: a sphere whose colour attribute morphs halfway to another, against
 * the same sphere coloured with the blend (per fragment and per vertex shading).
 */
export function renderMorphColorPair(spec: LightingSceneSpec) {
  const r = renderer(spec.size, spec.size);
  const draw = (colors: (g: BufferGeometry) => void) => {
    const material = new PhongModelMaterial({ ...spec.material, vertexColors: true });
    const s = buildLightingScene(spec, material);
    const mesh = s.mesh as Mesh;
    colors(mesh.geometry);
    mesh.updateMorphTargets();
    if (mesh.morphTargetInfluences?.length) mesh.morphTargetInfluences[0] = 0.5;
    const pixels = renderPixels(r, s.scene, s.camera);
    mesh.geometry.dispose();
    material.dispose();
    return pixels;
  };
  const base = (x: number, y: number): [number, number, number] => [0.5 + 0.5 * x, 0.2, 0.5 + 0.5 * y];
  const target = (_x: number, y: number, z: number): [number, number, number] => [0.1, 0.5 + 0.5 * z, 0.9 - 0.4 * y];
  const morphed = draw((g) => {
    g.setAttribute('color', colorAttribute(g, base));
    g.morphAttributes.color = [colorAttribute(g, target)];
    g.morphAttributes.position = [g.getAttribute('position').clone()]; // three's morph texture wants positions; these keep the shape
  });
  const blended = draw((g) => {
    g.setAttribute('color', colorAttribute(g, (x, y, z) => base(x, y).map((b, k) => 0.5 * b + 0.5 * target(x, y, z)[k]) as [number, number, number]));
  });
  const unmorphed = draw((g) => g.setAttribute('color', colorAttribute(g, base)));
  return { morphed, blended, unmorphed };
}

export function renderBatchedPair(spec: LightingSceneSpec) {
  const transform = new Matrix4().compose(new Vector3(-0.2, 0.1, 0), new Quaternion().setFromEuler(new Euler(-0.4, 0.2, 0.1)), new Vector3(0.8, 0.9, 0.6));
  const { meshPixels, otherPixels } = renderAgainstPlainMesh(spec, transform, new Color(0.9, 0.5, 0.3), (g, m, t, c) => {
    const bm = new BatchedMesh(1, g.getAttribute('position').count, g.getIndex()!.count, m);
    const instance = bm.addInstance(bm.addGeometry(g));
    bm.setMatrixAt(instance, t);
    bm.setColorAt(instance, c);
    return bm;
  });
  return { meshPixels, batchedPixels: otherPixels };
}

/**
 * Output path: PhongModelMaterial with only an emissive colour against MeshBasicMaterial of
 * that colour, under a given tone mapping and output colour space — both must leave the
 * shader through three's tonemapping and colorspace chunks alike.
 */
export function renderEmissiveVsBasic(args: { size: number; toneMapping: string; outputColorSpace: string; colors: number[] }) {
  const r = renderer(args.size, args.size);
  const mappings: Record<string, ToneMapping> = { none: NoToneMapping, linear: LinearToneMapping, reinhard: ReinhardToneMapping, aces: ACESFilmicToneMapping, agx: AgXToneMapping, neutral: NeutralToneMapping };
  r.toneMapping = mappings[args.toneMapping];
  r.toneMappingExposure = 1.3;
  r.outputColorSpace = args.outputColorSpace === 'linear' ? LinearSRGBColorSpace : SRGBColorSpace;
  const draw = (make: (c: Color) => Material) => {
    const scene = new Scene();
    const n = args.colors.length;
    args.colors.forEach((hex, i) => {
      // Emissive values above 1 so tone mapping has something to do.
      const quad = new Mesh(new PlaneGeometry(2 / n, 2), make(new Color(hex).multiplyScalar(1.6)));
      quad.position.x = -1 + (2 / n) * (i + 0.5);
      scene.add(quad);
    });
    const camera = new OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
    camera.position.z = 1;
    return renderPixels(r, scene, camera);
  };
  const ours = draw((c) => new PhongModelMaterial({ emissive: c, ambient: 0, diffuse: 0, specular: 0 }));
  const three = draw((c) => new MeshBasicMaterial({ color: c }));
  r.toneMapping = NoToneMapping;
  r.toneMappingExposure = 1;
  r.outputColorSpace = SRGBColorSpace;
  return { ours, three };
}

import { Color, DirectionalLight, DoubleSide, Mesh, type BufferGeometry, type Material, MeshPhongMaterial, Scene, Vector3 } from 'three';
import { PhongModelMaterial } from '../../../materials/PhongModelMaterial';
import { PHONG_MODEL_SCHEMA } from '../../../params/lighting';
import { addSchemaControls, createPanel } from '../../core/controls';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { createSplitView } from '../../core/splitView';
import { createViewport } from '../../core/viewport';
import { createOrbitCamera } from '../../core/orbitCamera';
import { LabLights } from './lights';
import { presets } from './presets';
import { probeGeometry, probeTexture } from './probe';
import { LIGHTING_PAGE_SCHEMA } from './state';

const FIXED: Record<string, { frame: 'view' | 'world'; direction: [number, number, number] } | null> = {
  none: null,
  'z-axis camera': { frame: 'view', direction: [0, 0, 1] },
  'y-axis camera': { frame: 'view', direction: [0, 1, 0] },
  'y-axis world': { frame: 'world', direction: [0, 1, 0] },
};
const MATERIAL_PREFIX = 'm.';

// The page's starting look (a warm diffuse colour, a white highlight); URL and presets override it.
const BASE_STATE = { 'm.diffuse': 'c8743a', 'm.specular': 'ffffff', 'm.shininess': '40' };

function mount(given: PageContext): () => void {
  const query = new URLSearchParams(BASE_STATE);
  for (const [k, v] of given.query) query.set(k, v);
  const ctx = { ...given, query };
  const page = createPageState(ctx, 'Lighting page', LIGHTING_PAGE_SCHEMA, '', [MATERIAL_PREFIX]);
  const mat = createPageState(ctx, 'PhongModelMaterial', PHONG_MODEL_SCHEMA, MATERIAL_PREFIX);
  ctx.report([...mat.problems, ...page.problems]);
  const view = createViewport(ctx.viewport);
  const split = createSplitView(ctx.viewport);
  const note = Object.assign(document.createElement('div'), { className: 'lab-overlay-note' });
  ctx.viewport.append(note);

  const { camera, orbit } = createOrbitCamera(view);
  camera.position.set(0, 0, 4.2);

  const scene = new Scene();
  scene.background = new Color(0x07080b);
  const lights = new LabLights();
  scene.add(lights, camera);
  // three's half has no material-owned lights: a camera-attached or world light stands in.
  const fixedStandIn = new DirectionalLight();
  scene.add(fixedStandIn, fixedStandIn.target);

  const texture = probeTexture();
  const ours = new PhongModelMaterial();
  const alt = new PhongModelMaterial(); // the right half when comparing two of our own settings
  const theirs = new MeshPhongMaterial();
  // three names a program after its material's name: that is how the overlay counts them.
  ours.name = alt.name = 'PhongModelMaterial';
  theirs.name = 'MeshPhongMaterial';
  const mesh = new Mesh<BufferGeometry, Material>(probeGeometry("sphere", 64), ours);
  scene.add(mesh);

  const materialOptions = (): Record<string, unknown> => {
    const v = mat.values;
    const fixed = FIXED[page.values.fixedLight as string];
    return {
      ...v,
      vertexColors: page.values.colorSource === 'vertex',
      map: page.values.colorSource === 'texture' ? texture : null,
      fixedLights: fixed ? [{ type: 'directional', ...fixed, intensity: 1 }] : [],
    };
  };

  let geometryKey = '';
  const apply = () => {
    const p = page.values;
    const options = materialOptions();
    ours.setOptions(options);
    alt.setOptions({
      ...options,
      shading: p.compare === 'other shading' ? (options.shading === 'vertex' ? 'fragment' : 'vertex') : options.shading,
      specularModel: p.compare === 'other specular model' ? (options.specularModel === 'phong' ? 'blinn' : 'phong') : options.specularModel,
    });
    // The plane shows both faces, so that without twoSided its back is dark, not gone.
    if (p.probe === 'plane') ours.side = alt.side = DoubleSide;
    const m = mat.values;
    theirs.color.copy(m.diffuse as Color);
    theirs.emissive.copy(m.emissive as Color);
    theirs.specular.copy(m.specular as Color);
    theirs.shininess = m.shininess as number;
    theirs.flatShading = false;
    theirs.vertexColors = ours.vertexColors;
    theirs.map = ours.map;
    theirs.side = ours.side;
    theirs.needsUpdate = true;
    const key = `${p.probe}/${p.segments}`;
    if (key !== geometryKey) {
      mesh.geometry.dispose();
      mesh.geometry = probeGeometry(p.probe as string, p.segments as number);
      geometryKey = key;
      if (p.probe === 'plane' && mat.values.twoSided) camera.position.set(0.6, 0.4, -4.2);
    }
    lights.apply(p);
    split.setEnabled(p.compare !== 'off');
    const describe = (o: PhongModelMaterial) => `PhongModelMaterial — ${o.shading}, ${o.specularModel}`;
    split.setLabels(describe(ours), p.compare === 'MeshPhongMaterial' ? `MeshPhongMaterial (three.js)${p.piCompensate ? ', lights × π' : ''}` : describe(alt));
  };
  apply();

  const gui = createPanel(ctx.panel, 'Lighting');
  addSchemaControls(gui, PHONG_MODEL_SCHEMA, mat.values, mat.control(apply));
  const pageControls = addSchemaControls(gui, LIGHTING_PAGE_SCHEMA, page.values, page.control(apply));
  for (const group of ['Compare', 'Ambient light', 'Directional light', 'Point light', 'Spot light']) pageControls.folders.get(group)?.close();

  const standInDir = new Vector3();
  const stop = view.loop((t) => {
    orbit.update();
    lights.animate(t);
    const fixed = FIXED[page.values.fixedLight as string];
    fixedStandIn.visible = false;
    if (fixed) {
      standInDir.fromArray(fixed.direction);
      if (fixed.frame === 'view') standInDir.transformDirection(camera.matrixWorld);
      fixedStandIn.position.copy(standInDir);
    }
    const r = view.renderer;
    split.render(
      r,
      () => r.render(scene, camera),
      () => {
        if (page.values.compare !== 'MeshPhongMaterial') {
          mesh.material = alt;
          r.render(scene, camera);
          mesh.material = ours;
          return;
        }
        // three's half: its material, and its lights × π when compensating (three divides by π).
        const scaleBy = page.values.piCompensate ? Math.PI : 1;
        const all = lights.all();
        for (const l of all) l.intensity *= scaleBy;
        fixedStandIn.visible = !!fixed;
        fixedStandIn.intensity = scaleBy;
        mesh.material = theirs;
        r.render(scene, camera);
        mesh.material = ours;
        fixedStandIn.visible = false;
        for (const l of all) l.intensity /= scaleBy;
      },
    );
    const programs = view.renderer.info.programs ?? [];
    const count = (name: string) => programs.filter((pr) => pr.name === name).length;
    note.textContent = `shader programs — PhongModelMaterial: ${count('PhongModelMaterial')} · MeshPhongMaterial: ${count('MeshPhongMaterial')}`;
  });

  return () => {
    stop();
    gui.destroy();
    orbit.dispose();
    split.dispose();
    ours.dispose();
    alt.dispose();
    theirs.dispose();
    texture.dispose();
    mesh.geometry.dispose();
    view.dispose();
  };
}

export const page: LabPage = {
  id: 'lighting',
  title: 'Lighting',
  order: 1,
  description:
    'The classic local lighting model — emissive + ambient + diffuse + specular — on the sphere test probe, next to three.js’s MeshPhongMaterial under the same lights. Drag to orbit; drag the divider to compare.',
  presets,
  schemas: [
    { owner: 'Lighting page', prefix: '', schema: LIGHTING_PAGE_SCHEMA },
    { owner: 'PhongModelMaterial', prefix: MATERIAL_PREFIX, schema: PHONG_MODEL_SCHEMA },
  ],
  mount,
};


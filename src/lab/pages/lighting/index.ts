import { renderedSignal } from '../../core/renderedSignal';
import {
  Color,
  DirectionalLight,
  DoubleSide,
  LinearSRGBColorSpace,
  Mesh,
  MeshPhongMaterial,
  NoColorSpace,
  Scene,
  SRGBColorSpace,
  Vector3,
  type BufferGeometry,
  type Material,
} from 'three';
import type { ParamValue } from '../../../params/schema';
import { PhongModelMaterial, type PhongModelOptions } from '../../../materials/PhongModelMaterial';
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
/** The page's "rendered" signal: document.body.dataset.rendered, set once the first frame of a mount is drawn. */
export const RENDERED_SIGNAL = 'lighting';
const CAMERA_DISTANCE = 4.2;
const BACKGROUND = 0x07080b;

// colorManagement 'none' (the lecture's ShaderMaterial): the numbers as written are the values
// lit. A THREE.Color holds linear values decoded from the sRGB text, so the written numbers are
// its sRGB components; they are handed on as they are, and the output is not encoded.
const asWritten = (c: Color): Color => c.clone().convertLinearToSRGB();
function colorsAsWritten(values: Record<string, ParamValue>): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const [k, v] of Object.entries(values)) out[k] = v instanceof Color ? asWritten(v) : v;
  return out;
}

/** What differs between the halves, said on the page (the split labels only name them). */
function explain(compare: string, brdf: string, compensated: boolean, asLecture: boolean): string {
  const lines: string[] = [];
  if (compare === 'MeshPhongMaterial' && brdf === 'classic')
    lines.push(
      `classic ≠ three: three divides the diffuse term by π${compensated ? ' (its lights are × π here)' : ''}, its specular is normalised Blinn-Phong — (p/2 + 1)/(4π) with Schlick's Fresnel — and it has no ambient colour of its own (c_a is always the diffuse colour). Compare 'other brdf': ours with brdf 'three', MeshPhongMaterial's maths.`,
    );
  else if (compare === 'MeshPhongMaterial') lines.push("brdf 'three' is MeshPhongMaterial's maths (diffuse / π, normalised Blinn-Phong with Fresnel): the halves should match.");
  else if (compare === 'other brdf')
    lines.push("Right: brdf '" + (brdf === 'classic' ? 'three' : 'classic') + "'. 'three' divides the diffuse term by π and normalises the specular ((p/2 + 1)/(4π), Schlick's Fresnel), as MeshPhongMaterial; 'classic' is the lecture's model, no π.");
  if (asLecture)
    lines.push(
      "Colours as the lecture's ShaderMaterial: the numbers written are the numbers lit and shown — no colour management. three's colour management instead decodes sRGB colours to linear (gamma ≈ 2.2), lights in linear space and encodes the sum for the screen: other numbers on screen for the same text.",
    );
  return lines.join(' ');
}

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
  // What differs between the halves, and what the colour management does: bottom right.
  const explanation = Object.assign(document.createElement('div'), { className: 'lab-overlay-note lighting-explain' });
  Object.assign(explanation.style, { left: 'auto', right: '10px', maxWidth: 'min(36%, 420px)', whiteSpace: 'normal', lineHeight: '1.35', fontSize: '11px', fontFamily: 'var(--font)' });
  ctx.viewport.append(note, explanation);
  const rendered = renderedSignal(RENDERED_SIGNAL);

  const { camera, orbit } = createOrbitCamera(view);
  camera.position.set(0, 0, CAMERA_DISTANCE);

  const scene = new Scene();
  const background = new Color(BACKGROUND);
  scene.background = background;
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

  const asLecture = () => page.values.colorManagement === 'none';
  const materialValues = () => (asLecture() ? colorsAsWritten(mat.values) : mat.values);
  const materialOptions = (): Record<string, unknown> => {
    const v = materialValues();
    const fixed = FIXED[page.values.fixedLight as string];
    return {
      ...v,
      vertexColors: page.values.colorSource === 'vertex',
      map: page.values.colorSource === 'texture' ? texture : null,
      fixedLights: fixed ? [{ type: 'directional', ...fixed, intensity: page.values.fixedIntensity as number }] : [],
    };
  };
  // three's lights × π for its half, when ours is on the classic model (no π) and compensation is on.
  const compensated = () => !!page.values.piCompensate && mat.values.brdf === 'classic';

  let geometryKey = '';
  let cameraKey = '';
  const apply = () => {
    const p = page.values;
    const lecture = asLecture();
    view.renderer.outputColorSpace = lecture ? LinearSRGBColorSpace : SRGBColorSpace;
    background.set(BACKGROUND);
    if (lecture) background.copy(asWritten(background));
    const textureSpace = lecture ? NoColorSpace : SRGBColorSpace;
    if (texture.colorSpace !== textureSpace) {
      texture.colorSpace = textureSpace;
      texture.needsUpdate = true;
    }
    const options = materialOptions();
    ours.setOptions(options);
    const other = <T>(on: boolean, value: T, a: T, b: T): T => (on ? (value === a ? b : a) : value);
    alt.setOptions({
      ...options,
      brdf: other(p.compare === 'other brdf', options.brdf, 'classic', 'three'),
      shading: other(p.compare === 'other shading', options.shading, 'fragment', 'vertex'),
      specularModel: other(p.compare === 'other specular model', options.specularModel, 'blinn', 'phong'),
      twoSided: other(p.compare === 'other twoSided', options.twoSided, true, false),
    } as PhongModelOptions); // the page's values, validated again by setOptions
    // The plane shows both faces (three's DoubleSide: the back face's normal turned towards the
    // viewer), so that without twoSided a back face lit from behind is dark, not gone.
    if (p.probe === 'plane') ours.side = alt.side = DoubleSide;
    const m = materialValues();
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
    const az = p.azimuth as number;
    const el = p.elevation as number;
    const viewKey = `${az}/${el}`;
    if (key !== geometryKey || viewKey !== cameraKey) {
      const rad = Math.PI / 180;
      camera.position.set(Math.sin(az * rad) * Math.cos(el * rad), Math.sin(el * rad), Math.cos(az * rad) * Math.cos(el * rad)).multiplyScalar(CAMERA_DISTANCE);
      // A plane with twoSided on and no view asked for: look at its back.
      if (p.probe === 'plane' && mat.values.twoSided && az === 0 && el === 0) camera.position.set(0.6, 0.4, -4.2);
      orbit.update();
      cameraKey = viewKey;
    }
    if (key !== geometryKey) {
      mesh.geometry.dispose();
      mesh.geometry = probeGeometry(p.probe as string, p.segments as number);
      geometryKey = key;
    }
    lights.apply(lecture ? colorsAsWritten(p) : p);
    split.setEnabled(p.compare !== 'off');
    const describe = (o: PhongModelMaterial) =>
      `PhongModelMaterial — ${o.shading}, ${o.specularModel}${o.brdf === 'three' ? ", brdf 'three'" : ''}${
        p.compare === 'other twoSided' || o.twoSided ? (o.twoSided ? ', twoSided |n·l|' : ', max(n·l, 0)') : ''
      }`;
    split.setLabels(describe(ours), p.compare === 'MeshPhongMaterial' ? `MeshPhongMaterial (three.js)${compensated() ? ', lights × π' : ''}` : describe(alt));
    explanation.textContent = explain(p.compare as string, mat.values.brdf as string, compensated(), lecture);
    explanation.style.display = explanation.textContent ? '' : 'none';
  };
  apply();

  const gui = createPanel(ctx.panel, 'Lighting');
  addSchemaControls(gui, PHONG_MODEL_SCHEMA, mat.values, mat.control(apply));
  const pageControls = addSchemaControls(gui, LIGHTING_PAGE_SCHEMA, page.values, page.control(apply));
  for (const group of ['Compare', 'View', 'Ambient light', 'Directional light', 'Point light', 'Spot light']) pageControls.folders.get(group)?.close();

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
        const scaleBy = compensated() ? Math.PI : 1;
        const all = lights.all();
        for (const l of all) l.intensity *= scaleBy;
        fixedStandIn.visible = !!fixed;
        fixedStandIn.intensity = scaleBy * (page.values.fixedIntensity as number);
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
    rendered.raise();
  });

  return () => {
    rendered.clear();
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
    'The classic local lighting model — emissive + ambient + diffuse + specular — on the sphere test probe, next to three.js’s MeshPhongMaterial under the same lights (three divides by π, normalises its specular and has no ambient colour of its own: ours with brdf ‘three’ is its maths). Drag to orbit; drag the divider to compare.',
  presets,
  schemas: [
    { owner: 'Lighting page', prefix: '', schema: LIGHTING_PAGE_SCHEMA },
    { owner: 'PhongModelMaterial', prefix: MATERIAL_PREFIX, schema: PHONG_MODEL_SCHEMA },
  ],
  mount,
};


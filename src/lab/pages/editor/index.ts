import { Color, Mesh, PointLight, DirectionalLight, AmbientLight, Scene, SphereGeometry, PlaneGeometry, type ShaderMaterial } from 'three';
import { PhongModelMaterial } from '../../../materials/PhongModelMaterial';
import { PatternMaterial } from '../../../materials/PatternMaterial';
import { expandShadingLabChunks } from '../../../materials/glslChunks';
import type { Schema } from '../../../params/schema';
import { createPanel } from '../../core/controls';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { createViewport } from '../../core/viewport';
import { createOrbitCamera } from '../../core/orbitCamera';
import { relabelLines, watchShaderErrors, withLineNumbers } from './shaderErrors';
import { applyPatch, makePatch } from './sourcePatch';

const MATERIALS: Record<string, () => ShaderMaterial> = {
  PhongModelMaterial: () => new PhongModelMaterial({ diffuse: 0xc8743a, specular: 0xffffff, shininess: 40, ambient: 0x3355aa }),
  'PatternMaterial (lit stripes)': () => new PatternMaterial({ pattern: 'stripes', antialias: 'fwidth', frequency: 10, lit: true, specular: 0x444444 }),
};

const EDITOR_SCHEMA = {
  material: { type: 'enum', values: Object.keys(MATERIALS), default: 'PhongModelMaterial', doc: 'Whose shader to edit.' },
  stage: { type: 'enum', values: ['fragment', 'vertex'], default: 'fragment', doc: 'Which stage of it.' },
  edit: {
    type: 'text',
    default: '',
    maxLength: 8000,
    doc: "Your edit of that shader: the lines that changed, written by the page whenever an edit compiles, so that a link shares it.",
  },
} as const satisfies Schema;

/** Lines where a GLSL function is defined: `type name(` at the start of a line. */
function functionsIn(source: string): { name: string; line: number }[] {
  const out: { name: string; line: number }[] = [];
  source.split('\n').forEach((text, line) => {
    const m = /^(?:float|vec[234]|void|mat[34]|bool|int|SlLightSums)\s+(\w+)\s*\(/.exec(text);
    if (m) out.push({ name: m[1], line });
  });
  return out;
}

function mount(ctx: PageContext): () => void {
  const state = createPageState(ctx, 'Shader editor', EDITOR_SCHEMA);
  ctx.report(state.problems);

  const layout = document.createElement('div');
  layout.className = 'editor-layout';
  const codePane = document.createElement('div');
  codePane.className = 'editor-code';
  const toolbar = document.createElement('div');
  toolbar.className = 'editor-toolbar';
  const jump = document.createElement('select');
  jump.setAttribute('aria-label', 'Jump to function');
  const apply = Object.assign(document.createElement('button'), { textContent: 'Compile  ⌃↵', title: 'Compile and use the edited shader (Ctrl+Enter)' });
  const reset = Object.assign(document.createElement('button'), { textContent: 'Reset', title: 'Back to the library’s shader' });
  toolbar.append(jump, apply, reset);
  const code = document.createElement('textarea');
  code.spellcheck = false;
  code.setAttribute('aria-label', 'Shader source');
  const log = document.createElement('div');
  log.className = 'editor-log';
  codePane.append(toolbar, code, log);
  const viewPane = document.createElement('div');
  viewPane.className = 'editor-view';
  layout.append(codePane, viewPane);
  ctx.viewport.append(layout);

  const view = createViewport(viewPane);
  const { camera, orbit } = createOrbitCamera(view);
  camera.position.set(0, 0, 4);
  const scene = new Scene();
  scene.background = new Color(0x07080b);
  const point = new PointLight(0xffaa66, 2, 0, 1);
  point.position.set(-2.5, 1.5, 2.5);
  const sun = new DirectionalLight(0xffffff, 1);
  sun.position.set(3, 4, 5);
  scene.add(sun, point, new AmbientLight(0x202030));

  let material: ShaderMaterial = MATERIALS[state.values.material as string]();
  const mesh = new Mesh(state.values.material === 'PhongModelMaterial' ? new SphereGeometry(1, 96, 48) : new PlaneGeometry(2.6, 2.6), material);
  scene.add(mesh);

  const stageKey = () => (state.values.stage === 'vertex' ? 'vertexShader' : 'fragmentShader');
  // The material's shader with the library's chunks written out (three's own includes stay):
  // every function it calls is there to read and edit, once.
  const librarySource = () => expandShadingLabChunks(material[stageKey()]);
  let original = librarySource();
  let lastGood = original;
  let pending: string | null = null;

  const showSource = (source: string) => {
    code.value = source;
    const fns = functionsIn(source);
    jump.replaceChildren(Object.assign(document.createElement('option'), { textContent: `Jump to a function (${fns.length})`, value: '' }), ...fns.map((f) => Object.assign(document.createElement('option'), { textContent: f.name, value: String(f.line) })));
  };
  showSource(original);

  // The URL's edit goes on top of the library's shader (compiled below, once the watcher is on).
  let fromUrl: string | null = null;
  if (state.values.edit) {
    try {
      fromUrl = applyPatch(original, state.values.edit as string);
      showSource(fromUrl);
    } catch (e) {
      ctx.report([...state.problems, `URL: the shader edit was not applied — ${(e as Error).message}; showing the library's shader.`]);
      state.set('edit', '');
      state.save();
    }
  }
  // The last good shader, as an edit of the library's, into the URL.
  const keepEdit = () => {
    const patch = makePatch(original, lastGood);
    if (patch.length > EDITOR_SCHEMA.edit.maxLength) {
      ctx.report([`The edit compiled but is too long to keep in the URL (${patch.length} characters of changed lines; at most ${EDITOR_SCHEMA.edit.maxLength}).`]);
      return;
    }
    state.set('edit', patch);
    state.save();
  };

  const stopWatching = watchShaderErrors(view.renderer, (message) => {
    // The library's own shader failing is a bug of ours: say so rather than show a black view.
    if (pending === null) return ctx.report([`The library's shader did not compile: ${message.split('\n')[0]}`]);
    // three prepends its own lines: number the errors by the lines of the text being edited.
    log.textContent = `Did not compile — still showing the last good shader.\n${relabelLines(message)}`;
    log.classList.add('has-error');
    ctx.report([`Shader did not compile: ${message.split('\n')[0]}`]);
    material[stageKey()] = lastGood;
    material.needsUpdate = true;
    pending = null;
  });

  const compile = () => {
    pending = code.value;
    material[stageKey()] = withLineNumbers(pending);
    material.needsUpdate = true;
    log.textContent = 'Compiling…';
    log.classList.remove('has-error');
    // The next frame compiles; if no error arrived by then, the edit is the new good state.
    requestAnimationFrame(() =>
      requestAnimationFrame(() => {
        if (pending === null) return;
        lastGood = pending;
        pending = null;
        log.textContent = 'Compiled. Orbit with the mouse; edit and press Ctrl+Enter again.';
        ctx.report([]);
        keepEdit();
      }),
    );
  };
  apply.addEventListener('click', compile);
  code.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' && (e.ctrlKey || e.metaKey)) {
      e.preventDefault();
      compile();
    }
    if (e.key === 'Tab') {
      e.preventDefault();
      code.setRangeText('  ', code.selectionStart, code.selectionEnd, 'end');
    }
  });
  reset.addEventListener('click', () => {
    showSource(original);
    compile();
  });
  jump.addEventListener('change', () => {
    const line = Number(jump.value);
    const at = code.value.split('\n').slice(0, line).join('\n').length + 1;
    code.focus();
    code.setSelectionRange(at, at);
    code.scrollTop = (line - 3) * parseFloat(getComputedStyle(code).lineHeight || '16');
  });

  const gui = createPanel(ctx.panel, 'Shader editor');
  const proxy = { ...state.values };
  const rebuild = () => {
    material.dispose();
    material = MATERIALS[state.values.material as string]();
    mesh.material = material;
    mesh.geometry.dispose();
    mesh.geometry = state.values.material === 'PhongModelMaterial' ? new SphereGeometry(1, 96, 48) : new PlaneGeometry(2.6, 2.6);
    original = lastGood = librarySource();
    showSource(original);
    log.textContent = '';
    state.set('edit', '');
  };
  gui.add(proxy, 'material', [...EDITOR_SCHEMA.material.values]).onChange((v: string) => {
    if (state.set('material', v)) rebuild();
    state.save();
  });
  gui.add(proxy, 'stage', [...EDITOR_SCHEMA.stage.values]).onChange((v: string) => {
    if (state.set('stage', v)) {
      original = lastGood = librarySource();
      showSource(original);
      state.set('edit', '');
    }
    state.save();
  });
  const help = document.createElement('p');
  help.className = 'editor-help';
  help.textContent =
    'The material’s own GLSL, as three compiles it, with the library’s chunks (#include <sl_…>) written out (three adds its uniforms, attributes and #version in front, and resolves its own includes). Try: make slBlinnSpecular return 0.0; replace slLambert’s max(dot(n, l), 0.0) with the lecture’s abs(dot(n, l)); square slDistanceAttenuation. A shader that does not compile is reported and the last good one keeps rendering. A compiled edit is kept in the URL: copy the link to share it.';
  ctx.panel.append(help);

  if (fromUrl !== null) compile();

  const stop = view.loop(() => {
    orbit.update();
    view.renderer.render(scene, camera);
  });
  return () => {
    stop();
    stopWatching();
    gui.destroy();
    orbit.dispose();
    material.dispose();
    mesh.geometry.dispose();
    view.dispose();
    layout.remove();
  };
}

export const page: LabPage = {
  id: 'editor',
  title: 'Shader editor',
  order: 9,
  description: 'Edit the library’s GLSL live — every lighting function of the materials is here — and see the result at once.',
  schemas: [{ owner: 'Shader editor', prefix: '', schema: EDITOR_SCHEMA }],
  mount,
};

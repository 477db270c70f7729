import type { Camera } from 'three';
import type { PageContext } from '../../core/page';
import { exportModuleSource } from './exportModule';
import type { EditorLayout } from './layout';
import type { createSession } from './session';
import type { Shape } from './state';

/** "Copy as module" and "Download PNG": the free mode's material as an ES module, the view as an image. */
export function wireExport(ctx: PageContext, layout: EditorLayout, session: ReturnType<typeof createSession>, view: { canvas: HTMLCanvasElement; camera: Camera; shape(): Shape }) {
  let moduleUrl = '';
  const save = (href: string, name: string) => Object.assign(document.createElement('a'), { href, download: name }).click();

  layout.copy.addEventListener('click', () => {
    const target = session.target();
    const good = session.lastGood();
    if (!target.free || !good) {
      ctx.report([target.free ? 'Nothing compiled yet to export.' : 'Copy as module exports your own THREE.ShaderMaterial: switch "mode" to free to write one (a library material is more than its GLSL).']);
      return;
    }
    const source = exportModuleSource({
      vertexShader: good.vertex,
      fragmentShader: good.fragment,
      lights: target.free.material.lights,
      uniforms: [...session.uniformValues().values()],
      shape: view.shape(),
      camera: { position: view.camera.position.toArray(), quaternion: view.camera.quaternion.toArray() },
    });
    layout.exportText.value = source;
    if (moduleUrl) URL.revokeObjectURL(moduleUrl);
    moduleUrl = URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
    layout.download.href = moduleUrl;
    layout.exported.hidden = false;
    const copied = navigator.clipboard?.writeText(source);
    const say = (m: string) => (layout.log.textContent = m);
    if (copied) copied.then(() => say('Module copied to the clipboard (and shown below the view).'), () => say('The browser kept the clipboard closed: the module is shown below the view, select it or download it.'));
    else say('The module is shown below the view: select it or download it.');
  });

  layout.png.addEventListener('click', () => {
    // preserveDrawingBuffer (createViewport) keeps the last frame readable between frames.
    view.canvas.toBlob((blob) => {
      if (!blob) return ctx.report(['The browser could not encode the view as a PNG.']);
      const url = URL.createObjectURL(blob);
      save(url, 'shader-view.png');
      setTimeout(() => URL.revokeObjectURL(url), 10_000);
    }, 'image/png');
  });

  return () => {
    if (moduleUrl) URL.revokeObjectURL(moduleUrl);
  };
}

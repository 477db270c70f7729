// A page with the lab's view modules and nothing else (test/browser/labView.test.ts): a white
// sphere, or a box with one colour per face, in the layout named by ?layout=.
import { BoxGeometry, Color, Mesh, MeshBasicMaterial, Scene, SphereGeometry } from 'three';
import type { DemoLayout } from '../../../src/lab/core/page';
import { createOrbitCamera } from '../../../src/lab/core/orbitCamera';
import { renderedSignal } from '../../../src/lab/core/renderedSignal';
import { createSplitView } from '../../../src/lab/core/splitView';
import { createViewport } from '../../../src/lab/core/viewport';

const params = new URLSearchParams(location.search);
const host = document.getElementById('host')!;
const view = createViewport(host, { antialias: false });
const split = createSplitView(host);
const { camera, orbit } = createOrbitCamera(view, { key: '' });
camera.position.set(0, 0, 4);
orbit.update();
split.setLayout(params.get('layout') as DemoLayout, { camera, target: orbit.target, azimuth: 90 });
split.setLabels('left', 'right');

const scene = new Scene();
scene.background = new Color(0x000000);
// Box faces in three's order: +x, −x, +y, −y, +z, −z.
const FACES = [0x00ff00, 0xff00ff, 0x0000ff, 0xffff00, 0xff0000, 0x00ffff].map((c) => new MeshBasicMaterial({ color: c }));
const mesh = params.get('object') === 'box' ? new Mesh(new BoxGeometry(1.2, 1.2, 1.2), FACES) : new Mesh(new SphereGeometry(1, 64, 32), new MeshBasicMaterial({ color: 0xffffff }));
scene.add(mesh);
const rendered = renderedSignal('view');
view.loop(() => {
  orbit.update();
  const draw = () => view.renderer.render(scene, camera);
  split.render(view.renderer, draw, draw);
  rendered.raise();
});

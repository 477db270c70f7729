import type { Camera, PerspectiveCamera, WebGLRenderer } from 'three';

/**
 * n views of one camera side by side on one canvas (scissored columns), each drawn by
 * `draw(i)`; the camera's aspect follows the column and is put back after.
 */
export function renderPanes(renderer: WebGLRenderer, camera: PerspectiveCamera, width: number, height: number, n: number, draw: (i: number, camera: Camera) => void): void {
  const aspect = camera.aspect;
  const columns = Array.from({ length: n + 1 }, (_, i) => Math.round((i * width) / n));
  renderer.setScissorTest(true);
  for (let i = 0; i < n; i++) {
    const w = columns[i + 1] - columns[i];
    renderer.setViewport(columns[i], 0, w, height);
    renderer.setScissor(columns[i], 0, w, height);
    camera.aspect = w / height;
    camera.updateProjectionMatrix();
    draw(i, camera);
  }
  renderer.setScissorTest(false);
  renderer.setViewport(0, 0, width, height);
  camera.aspect = aspect;
  camera.updateProjectionMatrix();
}

/** The labels over the columns, in one row at the top of the viewport (text only). */
export function paneLabels(host: HTMLElement): { set(labels: readonly string[]): void; dispose(): void } {
  const row = document.createElement('div');
  row.className = 'materials-labels';
  host.append(row);
  return {
    set(labels) {
      row.replaceChildren(...labels.map((t) => Object.assign(document.createElement('div'), { className: 'materials-label', textContent: t })));
    },
    dispose: () => row.remove(),
  };
}

import type { WebGLRenderer } from 'three';

/**
 * The text over the picture: the shader-program counter (top left) and what differs between
 * the two sides, and what the colour management does (bottom right). textContent only.
 */
export function createOverlay(host: HTMLElement) {
  const note = Object.assign(document.createElement('div'), { className: 'lab-overlay-note' });
  const explanation = Object.assign(document.createElement('div'), { className: 'lab-overlay-note lighting-explain' });
  Object.assign(explanation.style, { left: 'auto', right: '10px', maxWidth: 'min(36%, 420px)', whiteSpace: 'normal', lineHeight: '1.35', fontSize: '11px', fontFamily: 'var(--font)' });
  host.append(note, explanation);
  return {
    explain(text: string) {
      explanation.textContent = text;
      explanation.style.display = text ? '' : 'none';
    },
    /** three names a program after its material: PhongModelMaterial's stay at one per setting, MeshPhongMaterial's grow with the lights. */
    countPrograms(renderer: WebGLRenderer) {
      const programs = renderer.info.programs ?? [];
      const count = (name: string) => programs.filter((pr) => pr.name === name).length;
      note.textContent = `shader programs — PhongModelMaterial: ${count('PhongModelMaterial')} · MeshPhongMaterial: ${count('MeshPhongMaterial')}`;
    },
    dispose() {
      note.remove();
      explanation.remove();
    },
  };
}

import type { Texture } from 'three';
import { ImageFileError, IMAGE_TYPES, textureFromFile } from './imageFile';

/**
 * Loading the user's own image: a hidden file input (opened from the panel) and drag and
 * drop on the view. Failures come back as plain-text messages; nothing is ever inserted
 * as HTML, and the page carries on with what it had.
 */
export function attachImageInput(host: HTMLElement, onTexture: (t: Texture, name: string) => void, onProblem: (message: string) => void): { open(): void; dispose(): void } {
  const input = document.createElement('input');
  input.type = 'file';
  input.accept = IMAGE_TYPES.join(',');
  input.style.display = 'none';
  host.append(input);

  const load = async (file: File | undefined) => {
    if (!file) return;
    try {
      onTexture(await textureFromFile(file), file.name);
    } catch (e) {
      onProblem(e instanceof ImageFileError ? e.message : `${file.name}: could not be loaded (${e instanceof Error ? e.message : String(e)})`);
    }
  };
  input.addEventListener('change', () => {
    void load(input.files?.[0]);
    input.value = '';
  });
  const over = (e: DragEvent) => {
    e.preventDefault();
    host.classList.add('textures-drop');
  };
  const leave = () => host.classList.remove('textures-drop');
  const drop = (e: DragEvent) => {
    e.preventDefault();
    leave();
    const files = e.dataTransfer?.files;
    if (!files || files.length === 0) {
      onProblem('Nothing to load: drop an image file (PNG, JPEG, WebP, GIF, AVIF or BMP).');
      return;
    }
    void load(files[0]);
  };
  host.addEventListener('dragover', over);
  host.addEventListener('dragleave', leave);
  host.addEventListener('drop', drop);
  return {
    open: () => input.click(),
    dispose() {
      host.removeEventListener('dragover', over);
      host.removeEventListener('dragleave', leave);
      host.removeEventListener('drop', drop);
      input.remove();
    },
  };
}

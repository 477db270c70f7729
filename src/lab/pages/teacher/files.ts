/**
 * Files given to the page by a file input (several at once) or dropped on it, read as text
 * with their names. Nothing is parsed here: the caller checks each file's text.
 */
export interface DroppedFile {
  name: string;
  text: string;
}

export const readFiles = (files: Iterable<File>): Promise<DroppedFile[]> => Promise.all([...files].map(async (f) => ({ name: f.name, text: await f.text() })));

/** Calls `onFiles` with the files dropped on `zone`, and marks the zone while files are dragged over it. */
export function acceptDrops(zone: HTMLElement, onFiles: (files: File[]) => void): () => void {
  const over = (e: DragEvent) => {
    e.preventDefault(); // without it the browser opens the file instead of dropping it here
    zone.classList.add('dragging');
  };
  const leave = () => zone.classList.remove('dragging');
  const drop = (e: DragEvent) => {
    e.preventDefault();
    leave();
    const files = [...(e.dataTransfer?.files ?? [])];
    if (files.length) onFiles(files);
  };
  zone.addEventListener('dragover', over);
  zone.addEventListener('dragleave', leave);
  zone.addEventListener('drop', drop);
  return () => {
    zone.removeEventListener('dragover', over);
    zone.removeEventListener('dragleave', leave);
    zone.removeEventListener('drop', drop);
  };
}

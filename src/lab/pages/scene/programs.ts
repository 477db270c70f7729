import type { Light, Material, Object3D, WebGLRenderer } from 'three';

/** The lights under `root` (the overlay names their number beside the programs). */
export function countLights(root: Object3D): number {
  let n = 0;
  root.traverse((o) => void ((o as Light).isLight && n++));
  return n;
}

/**
 * The programs three compiled for a set of materials: each material's cached programs
 * (renderer.properties keeps one per light setup, shadow setup, fog…), shared ones
 * counted once. Names are not used: glTF materials carry the model's names.
 */
export function programsOf(renderer: WebGLRenderer, materials: Iterable<Material>): number {
  const seen = new Set<unknown>();
  for (const m of materials) {
    const programs = (renderer.properties.get(m) as { programs?: Map<string, unknown> }).programs;
    for (const p of programs?.values() ?? []) seen.add(p);
  }
  return seen.size;
}

export interface ProgramCounts {
  three: number;
  ours: number;
  /** renderer.info.programs.length: every program, shadow-map depth programs included. */
  all: number;
}

/** The on-screen counter; its numbers are also data attributes, for tests and scripts. */
export function createProgramOverlay(host: HTMLElement) {
  const note = document.createElement('div');
  note.className = 'lab-overlay-note scene-programs';
  host.append(note);
  const cell = (label: string, cls: string) => {
    const span = document.createElement('span');
    span.className = cls;
    const value = document.createElement('b');
    span.append(`${label} `, value);
    return { span, value };
  };
  const three = cell('three.js', 'scene-programs-three');
  const ours = cell('ours', 'scene-programs-ours');
  const all = cell('all', 'scene-programs-all');
  const lights = document.createElement('span');
  lights.className = 'scene-programs-lights';
  note.append('programs — ', three.span, ' · ', ours.span, ' · ', all.span, lights);
  return {
    show(c: ProgramCounts, lightCount: number, frame: number) {
      three.value.textContent = String(c.three);
      ours.value.textContent = String(c.ours);
      all.value.textContent = String(c.all);
      lights.textContent = ` — ${lightCount} lights`;
      Object.assign(note.dataset, { three: String(c.three), ours: String(c.ours), all: String(c.all), lights: String(lightCount), frame: String(frame) });
    },
    dispose: () => note.remove(),
  };
}

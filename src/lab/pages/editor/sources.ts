import { type ShaderMaterial } from 'three';
import { PatternMaterial, PhongModelMaterial } from '../../../index';
import type { LIBRARY_MATERIALS } from './state';

/** The library materials the page edits, configured to show what an edit changes. */
export const LIBRARY: Record<(typeof LIBRARY_MATERIALS)[number], () => ShaderMaterial> = {
  PhongModelMaterial: () => new PhongModelMaterial({ diffuse: 0xc8743a, specular: 0xffffff, shininess: 40, ambient: 0x3355aa }),
  'PatternMaterial (lit stripes)': () => new PatternMaterial({ pattern: 'stripes', antialias: 'fwidth', frequency: 10, lit: true, specular: 0x444444 }),
};

/** Function definitions (`type name(` at the start of a line), with their 1-based lines. */
export function functionsIn(source: string): { name: string; line: number }[] {
  const out: { name: string; line: number }[] = [];
  source.split('\n').forEach((text, i) => {
    const m = /^(?:float|vec[234]|void|mat[34]|bool|int|SlLightSums)\s+(\w+)\s*\(/.exec(text);
    if (m) out.push({ name: m[1], line: i + 1 });
  });
  return out;
}

// Each material registers only the GLSL chunks of its own folders (registerChunks), so that a
// bundle of one material holds no other folder's GLSL (npm run bench:size). That is only safe if
// every chunk a material's shaders include, directly or through other chunks, is registered by
// the material itself: checked here against three's ShaderChunk, emptied of ours first.
import { ShaderChunk } from 'three';
import { afterAll, describe, expect, it, vi } from 'vitest';
import { AA_SOURCES, GLSL_SOURCES, LIGHTING_SOURCES, PATTERN_SOURCES, TEXTURE_SOURCES } from '../../src/materials/glslSources';

const chunks = ShaderChunk as unknown as Record<string, string>;
const INCLUDE = /^[ \t]*#include +<(sl_\w+)>/gm;
const includesOf = (text: string): string[] => [...text.matchAll(INCLUDE)].map((m) => m[1]);
const dropOurChunks = () => {
  for (const key of Object.keys(chunks)) if (key.startsWith('sl_')) delete chunks[key];
};

/** The sl_ chunks `text` includes, directly or through chunks, that `table` lacks. */
function unresolved(text: string, table: Record<string, string>): string[] {
  const seen = new Set<string>();
  const missing = new Set<string>();
  const visit = (t: string): void => {
    for (const name of includesOf(t)) {
      if (seen.has(name)) continue;
      seen.add(name);
      if (table[name] === undefined) missing.add(name);
      else visit(table[name]);
    }
  };
  visit(text);
  return [...missing];
}

const asChunks = (...areas: Record<string, string>[]) => Object.fromEntries(areas.flatMap((a) => Object.entries(a)).map(([f, s]) => [`sl_${f}`, s]));

afterAll(() => {
  // Leave ShaderChunk as a full registration would (other files in this worker may rely on it).
  Object.assign(chunks, asChunks(GLSL_SOURCES));
});

describe('the GLSL folders a material registers', () => {
  it('each folder, with what it is registered with, includes only its own chunks', () => {
    const groups: [string, Record<string, string>[]][] = [
      ['lighting', [LIGHTING_SOURCES]],
      ['texture', [TEXTURE_SOURCES]],
      ['aa', [AA_SOURCES]],
      ['pattern + aa', [PATTERN_SOURCES, AA_SOURCES]],
    ];
    for (const [label, areas] of groups) {
      const table = asChunks(...areas);
      expect(unresolved(Object.values(table).join('\n'), table), label).toEqual([]);
    }
    // …and a folder alone is not closed where it is registered with another: the check can fail.
    expect(unresolved(Object.values(asChunks(PATTERN_SOURCES)).join('\n'), asChunks(PATTERN_SOURCES)).length).toBeGreaterThan(0);
  });

  const cases: [string, () => Promise<{ vertexShader: string; fragmentShader: string }>][] = [
    ['PhongModelMaterial', async () => new (await import('../../src/materials/PhongModelMaterial')).PhongModelMaterial()],
    ['PhongModelMaterial (vertex shading, world space)', async () => new (await import('../../src/materials/PhongModelMaterial')).PhongModelMaterial({ shading: 'vertex', space: 'world' })],
    ['PatternMaterial (lit)', async () => new (await import('../../src/materials/PatternMaterial')).PatternMaterial({ lit: true, antialias: 'supersample' })],
    ['TextureMaterial', async () => new (await import('../../src/materials/TextureMaterial')).TextureMaterial()],
    ['PatternGroundTruthMaterial', async () => new (await import('../../src/materials/pattern/PatternGroundTruthMaterial')).PatternGroundTruthMaterial()],
  ];
  for (const [label, make] of cases) {
    it(`${label}, made first in a fresh module graph, registers every chunk its shaders include`, async () => {
      dropOurChunks();
      vi.resetModules(); // a fresh glslChunks: nothing registered yet
      const material = await make();
      const ours = Object.fromEntries(Object.entries(chunks).filter(([k]) => k.startsWith('sl_')));
      expect(Object.keys(ours).length, 'registered chunks').toBeGreaterThan(0);
      const shaders = `${material.vertexShader}\n${material.fragmentShader}`;
      expect(includesOf(shaders).length, 'includes in its shaders').toBeGreaterThan(0);
      expect(unresolved(shaders, ours)).toEqual([]);
    });
  }

  it('the check fails for a shader that needs a chunk of a folder not registered', async () => {
    dropOurChunks();
    vi.resetModules();
    await import('../../src/materials/TextureMaterial').then((m) => new m.TextureMaterial());
    const ours = Object.fromEntries(Object.entries(chunks).filter(([k]) => k.startsWith('sl_')));
    expect(unresolved('#include <sl_stripesBox>', ours)).toEqual(['sl_stripesBox']);
  });
});

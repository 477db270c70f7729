import { describe, expect, it } from 'vitest';
import { PatternMaterial } from '../../src/materials/PatternMaterial';
import { PhongModelMaterial } from '../../src/materials/PhongModelMaterial';
import { TextureMaterial } from '../../src/materials/TextureMaterial';

// The chunks common onBeforeCompile recipes replace: our shaders keep three's include points.
const VERTEX = ['common', 'begin_vertex', 'beginnormal_vertex', 'project_vertex', 'fog_vertex', 'clipping_planes_vertex', 'logdepthbuf_vertex'];
const FRAGMENT = ['common', 'color_fragment', 'alphatest_fragment', 'normal_fragment_begin', 'normal_fragment_maps', 'emissivemap_fragment', 'lights_fragment_maps', 'lights_fragment_end', 'aomap_fragment', 'opaque_fragment', 'tonemapping_fragment', 'colorspace_fragment', 'fog_fragment', 'dithering_fragment'];

const materials = {
  PhongModelMaterial: () => new PhongModelMaterial(),
  'PatternMaterial (lit)': () => new PatternMaterial({ lit: true }),
  'TextureMaterial (lit)': () => new TextureMaterial({ lit: true }),
};

describe('three’s #include hook points', () => {
  for (const [name, make] of Object.entries(materials)) {
    it(`${name} keeps them`, () => {
      const m = make();
      for (const chunk of VERTEX) expect([chunk, m.vertexShader.includes(`#include <${chunk}>`)]).toEqual([chunk, true]);
      for (const chunk of FRAGMENT) expect([chunk, m.fragmentShader.includes(`#include <${chunk}>`)]).toEqual([chunk, true]);
    });
  }
  it('PhongModelMaterial reads its map through three’s map_fragment', () => {
    expect(new PhongModelMaterial().fragmentShader).toContain('#include <map_fragment>');
  });
});

import { describe, expect, it } from 'vitest';
import { EXERCISES } from '../../src/lab/pages/exercises/data';

// The exercise data: the lecture's fifteen, in its order, each complete and each graded on
// views that differ in camera AND in a light or parameter (so a hard-coded picture fails).

const uniformsDeclared = (glsl: string) => [...glsl.matchAll(/^\s*uniform\s+\w+\s+(\w+)/gm)].map((m) => m[1]);

describe('the exercises', () => {
  it('are the lecture’s fifteen, in its order', () => {
    expect(EXERCISES.map((e) => e.id)).toEqual([
      'diffuse-clamp',
      'two-sided-abs',
      'diffuse-ambient',
      'phong-specular',
      'blinn-phong',
      'full-model',
      'vertex-colour',
      'gouraud',
      'point-light-view',
      'world-space',
      'texture-lookup',
      'texture-bias',
      'stripes',
      'stripes-smoothstep',
      'stripes-fwidth',
    ]);
  });

  describe.each(EXERCISES.map((e) => [e.id, e] as const))('%s', (_id, ex) => {
    it('has a statement, hints, a starter that is not the solution, and known mistakes that are neither', () => {
      expect(ex.statement.length).toBeGreaterThan(60);
      expect(ex.hints.length).toBeGreaterThan(0);
      expect(ex.starter).not.toEqual(ex.solution);
      expect(ex.mistakes.length).toBeGreaterThan(0);
      for (const m of ex.mistakes) {
        expect(m.code, m.id).not.toEqual(ex.solution);
        expect(m.message.length, m.id).toBeGreaterThan(30);
      }
      expect(new Set(ex.mistakes.map((m) => m.id)).size).toBe(ex.mistakes.length);
    });

    it('is graded on at least two views that differ in camera and in a light or parameter', () => {
      expect(ex.views.length).toBeGreaterThanOrEqual(2);
      const [a, b] = ex.views;
      expect(b.camera).not.toEqual(a.camera);
      expect(Object.keys(b.uniforms).sort()).toEqual(Object.keys(a.uniforms).sort());
      expect(Object.keys(a.uniforms).some((k) => JSON.stringify(a.uniforms[k]) !== JSON.stringify(b.uniforms[k]))).toBe(true);
    });

    it('gives every uniform the starter and the solution declare (three’s own aside) a value in every view', () => {
      for (const code of [ex.starter, ex.solution]) {
        for (const name of uniformsDeclared(code.vertex + code.fragment)) {
          for (const v of ex.views) expect(v.uniforms, `${name} in "${v.label}"`).toHaveProperty(name);
        }
      }
    });

    it('has a target drawn by the library’s material, from the view’s own values', () => {
      const specs = ex.views.map((v) => ex.target(v));
      expect(new Set(specs.map((s) => s.material)).size).toBe(1);
      expect(['phong', 'pattern', 'texture']).toContain(specs[0].material);
      expect(JSON.stringify(specs[1])).not.toBe(JSON.stringify(specs[0]));
    });
  });
});

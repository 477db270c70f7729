// The published build ships the GLSL files without their comments (tools/build/glslComments.ts,
// vite.lib.config.ts). The shader must be the same: the same tokens in the same order, each
// line's code (directives included) on a line of its own as before.
import { describe, expect, it } from 'vitest';
import { GLSL_SOURCES } from '../../src/materials/glslSources';
import { stripGlslComments } from '../../tools/build/glslComments';

// The oracle: comments cut by a regular expression, then the text as whitespace-separated tokens.
const tokens = (glsl: string): string[] => glsl.replace(/\/\/[^\n]*/g, ' ').split(/\s+/).filter(Boolean);
const directives = (glsl: string): string[] => glsl.split('\n').map((l) => l.replace(/\/\/.*$/, '').trim()).filter((l) => l.startsWith('#'));

describe('stripGlslComments', () => {
  it('keeps every token and every directive line of every library file, and drops the comments', () => {
    for (const [file, source] of Object.entries(GLSL_SOURCES)) {
      const out = stripGlslComments(source);
      expect(tokens(out), file).toEqual(tokens(source));
      expect(directives(out), file).toEqual(directives(source));
      expect(out, file).not.toContain('//');
      expect(out.length, file).toBeLessThan(source.length); // every file has its header comment
    }
  });

  it('keeps the code before a trailing comment and the lines as they were', () => {
    expect(stripGlslComments('// head\n#ifndef A\nfloat x = 1.0; // why\n\n  return x;\n#endif\n')).toBe('#ifndef A\nfloat x = 1.0;\n  return x;\n#endif\n');
  });

  it('refuses a block comment, which it does not handle', () => {
    expect(() => stripGlslComments('float /* no */ x;')).toThrow(/block comment/);
  });
});

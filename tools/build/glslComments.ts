import type { Plugin } from 'vite';

/**
 * GLSL without its comments: `//` to the end of a line (GLSL has no strings, so `//` always
 * begins one) and the lines left empty by that, other lines exactly as they were. A
 * comment-only line goes entirely, so the code's lines, directives included, are kept in order.
 */
export function stripGlslComments(source: string): string {
  if (source.includes('/*')) throw new Error('stripGlslComments: a block comment (/* */); the library writes // comments only');
  const lines = source.split('\n').map((line) => {
    const at = line.indexOf('//');
    return at < 0 ? line : line.slice(0, at).trimEnd();
  });
  return lines.filter((line) => line.trim() !== '').join('\n') + (source.endsWith('\n') ? '\n' : '');
}

/**
 * For the published build only (vite.lib.config.ts): the library's GLSL files (imported as
 * `?raw` strings) ship without their comments, which are more than half of their text; a
 * shader compiled from them is the same. The lab, the tests and src/glsl keep the comments.
 */
export function glslWithoutComments(): Plugin {
  return {
    name: 'shading-lab:glsl-without-comments',
    enforce: 'post',
    transform(code, id) {
      if (!/\/src\/glsl\/.+\.glsl\?raw$/.test(id.replace(/\\/g, '/'))) return null;
      const m = /^export default (".*");?\s*$/s.exec(code);
      if (!m) throw new Error(`glslWithoutComments: ${id} is not a ?raw string module`);
      return { code: `export default ${JSON.stringify(stripGlslComments(JSON.parse(m[1])))};\n`, map: null };
    },
  };
}

import { existsSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { pathToFileURL } from 'node:url';
import { build } from 'vite';
import { afterAll, describe, expect, it } from 'vitest';
import { REPO_ROOT } from '../../tools/browser/server';

// Built inside the repository so that the bare 'three' import resolves from node_modules.
const outDir = join(REPO_ROOT, 'node_modules', '.cache', 'shading-lab-build-test');

afterAll(() => rmSync(outDir, { recursive: true, force: true }));

const jsFiles = (dir: string): string[] =>
  readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? jsFiles(join(dir, e.name)) : e.name.endsWith('.js') ? [join(dir, e.name)] : []));

describe('npm run build (library)', () => {
  it('writes ES modules, one per source module, that import three as a bare specifier and work', async () => {
    await build({ configFile: join(REPO_ROOT, 'vite.lib.config.ts'), root: REPO_ROOT, logLevel: 'error', build: { outDir, emptyOutDir: true } });
    // the entries of package.json "exports"
    const pkg = JSON.parse(readFileSync(join(REPO_ROOT, 'package.json'), 'utf8'));
    for (const entry of ['.', './reference', './tsl', './webgpu']) {
      const file = join(outDir, relative('dist', pkg.exports[entry].import));
      expect(existsSync(file), `${entry} → ${file}`).toBe(true);
    }
    const files = jsFiles(outDir);
    expect(files.length).toBeGreaterThan(20);
    for (const file of files) {
      const code = readFileSync(file, 'utf8');
      // the only bare imports are three's (three/tsl and three/webgpu for the node entries); three itself is not bundled in
      for (const [, spec] of code.matchAll(/^import[^'"]*from "([^"]+)";/gm)) expect(spec.startsWith('.') || ['three', 'three/tsl', 'three/webgpu'].includes(spec), `${relative(outDir, file)}: ${spec}`).toBe(true);
      expect(code).not.toMatch(/class WebGLRenderer/);
    }
    expect(readFileSync(join(outDir, 'materials', 'PhongModelMaterial.js'), 'utf8')).toMatch(/^import \{[^}]+\} from "three";/m);
    // the GLSL files ship without their comments (tools/build/glslComments.ts), their code intact
    const blinn: string = (await import(pathToFileURL(join(outDir, 'glsl', 'lighting', 'blinnSpecular.glsl.js')).href)).default;
    expect(blinn).toMatch(/^#ifndef SL_FNC_BLINNSPECULAR$/m);
    expect(blinn).toContain('float slBlinnSpecular(');
    expect(blinn).not.toContain('//');
    // WebGL users pay nothing for the node entries: nothing 'shading-lab' imports reaches three/tsl or three/webgpu
    const reached = new Set<string>();
    const visit = (file: string): void => {
      if (reached.has(file)) return;
      reached.add(file);
      const code = readFileSync(file, 'utf8');
      expect(code, `${relative(outDir, file)} (reached from index.js)`).not.toMatch(/from "three\/(tsl|webgpu)"/);
      for (const [, spec] of code.matchAll(/^(?:import|export)[^'"]*from "(\.[^"]+)";/gm)) visit(join(dirname(file), spec));
    };
    visit(join(outDir, 'index.js'));
    expect(reached.size).toBeGreaterThan(20);
    const lib = await import(pathToFileURL(join(outDir, 'index.js')).href);
    const m = new lib.PhongModelMaterial({ shininess: 12 });
    expect(m.shininess).toBe(12);
    expect(m.fragmentShader).toContain('phongSceneLights');
    expect(() => new lib.PhongModelMaterial({ shininess: -1 })).toThrow(lib.OptionError);
    const reference = await import(pathToFileURL(join(outDir, 'reference', 'index.js')).href);
    expect(reference.lambert([0, 0, 1], [0, 0, 1])).toBe(1);
  });
});

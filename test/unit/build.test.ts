import { existsSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { build } from 'vite';
import { afterAll, describe, expect, it } from 'vitest';
import { REPO_ROOT } from '../browser/harness/server';

// Built inside the repository so that the bare 'three' import resolves from node_modules.
const outDir = join(REPO_ROOT, 'node_modules', '.cache', 'shading-lab-build-test');

afterAll(() => rmSync(outDir, { recursive: true, force: true }));

describe('npm run build (library)', () => {
  it('writes one ES module that imports three as a bare specifier and works', async () => {
    await build({ configFile: join(REPO_ROOT, 'vite.lib.config.ts'), root: REPO_ROOT, logLevel: 'error', build: { outDir, emptyOutDir: true } });
    const file = join(outDir, 'index.js');
    expect(existsSync(file)).toBe(true);
    const code = readFileSync(file, 'utf8');
    expect(code).toMatch(/^import \{[^}]+\} from "three";/m);
    // three itself is not bundled in
    expect(code).not.toMatch(/class WebGLRenderer/);
    const lib = await import(pathToFileURL(file).href);
    const m = new lib.PhongModelMaterial({ shininess: 12 });
    expect(m.shininess).toBe(12);
    expect(m.fragmentShader).toContain('phongSceneLights');
    expect(() => new lib.PhongModelMaterial({ shininess: -1 })).toThrow(lib.OptionError);
  });
});

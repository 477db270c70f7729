import { execFile, execFileSync } from 'node:child_process';
import { cpSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import ts from 'typescript';
import { beforeAll, describe, expect, it } from 'vitest';
import { bundle, consumerDir, familyViolations, measure, type Family } from '../../scripts/bundleSizes.mjs';
import { PATTERN_SCHEMA } from '../../src/params/pattern';
import { FIXED_LIGHT_SCHEMA, PHONG_MODEL_SCHEMA } from '../../src/params/lighting';
import { TEXTURE_SCHEMA } from '../../src/params/texture';
import { REPO_ROOT } from '../../tools/browser/server';

// The package as a user gets it: `npm run build:lib` (the library, its declarations, the
// specifier fix-up), the files `npm pack` would publish copied into a user's project
// (test/package/.consumer/node_modules/shading-lab), and that project type-checked with
// moduleResolution nodenext, node16 and bundler (strict, skipLibCheck false), run by Node,
// and bundled.
const CONSUMER = join(REPO_ROOT, 'test', 'package', '.consumer');
const INSTALLED = join(CONSUMER, 'node_modules', 'shading-lab');
const TSC = join(REPO_ROOT, 'node_modules', 'typescript', 'bin', 'tsc');
const RESOLUTIONS = ['nodenext', 'node16', 'bundler'] as const;

const files = (dir: string): string[] =>
  readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? files(join(dir, e.name)) : [join(dir, e.name)]));

// The three type-checks run side by side (each takes seconds: skipLibCheck false checks @types/three).
let checks: Record<(typeof RESOLUTIONS)[number], Promise<{ status: number; output: string }>>;
const typeCheck = (resolution: string) =>
  new Promise<{ status: number; output: string }>((done) => {
    execFile(process.execPath, [TSC, '-p', join(CONSUMER, `tsconfig.${resolution}.json`), '--pretty', 'false'], { cwd: CONSUMER, encoding: 'utf8' }, (error, stdout, stderr) =>
      done({ status: error ? ((error as { code?: number }).code ?? 1) : 0, output: stdout + stderr }),
    );
  });

beforeAll(() => {
  execFileSync('npm', ['run', 'build:lib'], { cwd: REPO_ROOT, stdio: 'pipe' });
  // What `npm pack` publishes ("files", package.json, README, LICENSE), as an install puts it.
  const [packed] = JSON.parse(execFileSync('npm', ['pack', '--dry-run', '--json', '--ignore-scripts'], { cwd: REPO_ROOT, encoding: 'utf8' })) as { files: { path: string }[] }[];
  rmSync(join(CONSUMER, 'node_modules'), { recursive: true, force: true });
  for (const { path } of packed.files) {
    mkdirSync(dirname(join(INSTALLED, path)), { recursive: true });
    cpSync(join(REPO_ROOT, path), join(INSTALLED, path));
  }
  checks = { nodenext: typeCheck('nodenext'), node16: typeCheck('node16'), bundler: typeCheck('bundler') };
}, 180_000);

describe('the published package', () => {
  it('publishes the library, its declarations, README and LICENSE, and nothing of the lab', () => {
    const published = files(INSTALLED).map((f) => relative(INSTALLED, f));
    expect(published).toEqual(expect.arrayContaining(['package.json', 'README.md', 'LICENSE', 'dist/index.js', 'dist/reference/index.js', 'dist/types/index.d.ts', 'dist/types/reference/index.d.ts']));
    expect(published.filter((p) => /(^|\/)(lab|cli)\//.test(p) || /url\.(js|d\.ts)$/.test(p))).toEqual([]);
  });

  it('declarations name real files (./x.js, ./x/index.js) and no bundler-only modules (?raw)', () => {
    const declarations = files(join(INSTALLED, 'dist', 'types')).filter((f) => f.endsWith('.d.ts'));
    expect(declarations.length).toBeGreaterThan(20);
    for (const file of declarations) {
      const text = readFileSync(file, 'utf8');
      for (const [, spec] of text.matchAll(/(?:from\s*|import\s*\(\s*|import\s+)['"]([^'"]+)['"]/g)) {
        const where = `${relative(INSTALLED, file)}: '${spec}'`;
        expect(spec, where).not.toMatch(/\?|\.glsl$/);
        if (spec.startsWith('.')) expect(spec, where).toMatch(/\.js$/);
        else expect(spec, where).toMatch(/^three(\/|$)/);
      }
    }
  });

  it.each(RESOLUTIONS)('type-checks a user project under moduleResolution %s (strict, skipLibCheck false; misspelt options are errors)', async (resolution) => {
    // consumer.ts has a @ts-expect-error line per misspelt option: were one not an error,
    // tsc would fail with TS2578 (unused directive).
    const { status, output } = await checks[resolution];
    expect(output).toBe('');
    expect(status).toBe(0);
  });

  it('shows each option’s schema doc when an editor hovers it (under nodenext)', () => {
    const file = join(CONSUMER, 'hover.ts');
    const text = [
      "import { PhongModelMaterial, PatternMaterial, TextureMaterial } from 'shading-lab';",
      'const m = new PhongModelMaterial({ shininess: 3, fixedLights: [{ intensity: 2 }] });',
      'm.specularModel = "phong";',
      "new PatternMaterial({ antialias: 'box' });",
      "new TextureMaterial({ lod: 'auto' });",
    ].join('\n');
    const config = ts.getParsedCommandLineOfConfigFile(join(CONSUMER, 'tsconfig.nodenext.json'), {}, {
      ...ts.sys,
      onUnRecoverableConfigFileDiagnostic: (d) => {
        throw new Error(ts.flattenDiagnosticMessageText(d.messageText, '\n'));
      },
    })!;
    const service = ts.createLanguageService({
      getScriptFileNames: () => [file],
      getScriptVersion: () => '1',
      getScriptSnapshot: (f) => ts.ScriptSnapshot.fromString(f === file ? text : readFileSync(f, 'utf8')),
      getCurrentDirectory: () => CONSUMER,
      getCompilationSettings: () => config.options,
      getDefaultLibFileName: (o) => ts.getDefaultLibFilePath(o),
      fileExists: (f) => f === file || ts.sys.fileExists(f),
      readFile: (f) => (f === file ? text : ts.sys.readFile(f)),
      readDirectory: ts.sys.readDirectory,
      directoryExists: ts.sys.directoryExists,
      getDirectories: ts.sys.getDirectories,
      realpath: ts.sys.realpath,
    });
    const hover = (word: string) => {
      const info = service.getQuickInfoAtPosition(file, text.indexOf(word) + 1);
      return { doc: ts.displayPartsToString(info?.documentation), tags: (info?.tags ?? []).map((t) => `@${t.name} ${ts.displayPartsToString(t.text)}`) };
    };
    expect(hover('shininess').doc).toContain(PHONG_MODEL_SCHEMA.shininess.doc);
    expect(hover('shininess').doc).toContain('Allowed: a finite number ≥ 0.');
    expect(hover('shininess').tags).toEqual(['@defaultValue `30`']);
    expect(hover('intensity').doc).toContain(FIXED_LIGHT_SCHEMA.intensity.doc); // an option of a list item
    expect(hover('specularModel').doc).toBe(PHONG_MODEL_SCHEMA.specularModel.doc); // a property of the material
    expect(hover('antialias').doc).toBe(PATTERN_SCHEMA.antialias.doc);
    expect(hover('lod').doc).toBe(TEXTURE_SCHEMA.lod.doc);
  });

  it('runs in Node from its two "exports" entries, by name', () => {
    const script = join(CONSUMER, 'run.mjs');
    writeFileSync(
      script,
      [
        "import { PhongModelMaterial, OptionError } from 'shading-lab';",
        "import { lambert } from 'shading-lab/reference';",
        'const m = new PhongModelMaterial({ shininess: 12 });',
        'let error = null;',
        'try { new PhongModelMaterial({ shininess: -1 }); } catch (e) { error = e; }',
        'console.log(JSON.stringify({ shininess: m.shininess, optionError: error instanceof OptionError, lambert: lambert([0, 0, 1], [0, 0, 1]) }));',
      ].join('\n'),
    );
    try {
      const out = execFileSync(process.execPath, [script], { cwd: CONSUMER, encoding: 'utf8' });
      expect(JSON.parse(out)).toEqual({ shininess: 12, optionError: true, lambert: 1 });
    } finally {
      rmSync(script);
    }
  });

  it('is tree-shaken: a bundle of one material holds neither of the other two', async () => {
    const pkg = JSON.parse(readFileSync(join(REPO_ROOT, 'package.json'), 'utf8'));
    expect(pkg.sideEffects).toBe(false);
    const dir = consumerDir('shading-lab-tree-shaking-test');
    try {
      const others: Record<string, string[]> = {
        PhongModelMaterial: ['PatternMaterial', 'TextureMaterial'],
        PatternMaterial: ['PhongModelMaterial', 'TextureMaterial'],
        TextureMaterial: ['PhongModelMaterial', 'PatternMaterial'],
      };
      for (const [name, absent] of Object.entries(others)) {
        const code = await bundle(name, dir);
        expect(code, name).toContain(`"${name}"`); // its type name: the class is there
        for (const other of absent) expect(code, `${name} bundle`).not.toContain(`"${other}"`);
      }
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  }, 120_000);

  it("holds only what a material reaches: no other folder's GLSL, and nothing of the other renderer's entry", async () => {
    const dir = consumerDir('shading-lab-bundle-families-test');
    try {
      const cases: { name: string | null; from: string; family: Family; noGlsl: RegExp | null }[] = [
        { name: 'PhongModelMaterial', from: 'shading-lab', family: 'webgl', noGlsl: /^glsl\/(aa|pattern|texture)\// },
        { name: 'TextureMaterial', from: 'shading-lab', family: 'webgl', noGlsl: /^glsl\/(aa|pattern)\// },
        { name: 'PatternMaterial', from: 'shading-lab', family: 'webgl', noGlsl: /^glsl\/texture\// },
        { name: null, from: 'shading-lab', family: 'webgl', noGlsl: null },
        { name: 'PhongModelNodeMaterial', from: 'shading-lab/webgpu', family: 'webgpu', noGlsl: null },
        { name: null, from: 'shading-lab/webgpu', family: 'webgpu', noGlsl: null },
        { name: null, from: 'shading-lab/tsl', family: 'webgpu', noGlsl: null },
      ];
      for (const c of cases) {
        const m = await measure(c.name, dir, c.from);
        const label = `${c.from} ${c.name ?? '*'}`;
        expect(m.modules.length, label).toBeGreaterThan(0);
        expect(familyViolations(c.family, m), label).toEqual([]);
        const noGlsl = c.noGlsl;
        if (noGlsl) expect(m.modules.filter((p) => noGlsl.test(p)), label).toEqual([]);
      }
      // …and the check can fail: the node entry's modules and import, judged as a WebGL bundle's
      const webgpuModules = (await measure(null, dir, 'shading-lab/webgpu')).modules;
      expect(familyViolations('webgl', { modules: webgpuModules, imports: ['three/webgpu'] }).length).toBeGreaterThan(0);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  }, 120_000);
});

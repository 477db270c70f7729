#!/usr/bin/env node
// What a user's bundle pays for shading-lab: for each import below, a consumer module that
// imports only that from 'shading-lab' (resolved by name, through package.json "exports" and
// "sideEffects", as a user's bundler resolves it) is bundled by Vite (Rollup, minified by
// esbuild) with three left external. The minified and gzip sizes go to
// bench/results/bundle-sizes.md (or the file given by --out), with what each bundle is made of
// (GROUPS: the library's modules by path) and a check that neither family of entries, WebGL
// ('shading-lab') or WebGPU ('shading-lab/webgpu', 'shading-lab/tsl'), pulls in the other.
//
//   node scripts/bundleSizes.mjs              builds the library first (vite.lib.config.ts)
//   node scripts/bundleSizes.mjs --no-build   measures the dist/ that is there
//   node scripts/bundleSizes.mjs --json       also prints the rows as JSON
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const outArg = args.indexOf('--out');
const OUT = outArg >= 0 ? args[outArg + 1] : join(ROOT, 'bench', 'results', 'bundle-sizes.md');

/**
 * What the consumer imports: a name from an entry ('shading-lab' unless `from` says), or null for
 * everything (import * and use it all). `family` is the side of the package it belongs to: a
 * bundle of one family must hold no module of the other (FAMILY_MODULES).
 */
export const CASES = [
  { label: 'PhongModelMaterial', name: 'PhongModelMaterial', family: 'webgl' },
  { label: 'PatternMaterial', name: 'PatternMaterial', family: 'webgl' },
  { label: 'TextureMaterial', name: 'TextureMaterial', family: 'webgl' },
  { label: 'everything (`import *`)', name: null, family: 'webgl' },
  { label: 'PhongModelNodeMaterial', name: 'PhongModelNodeMaterial', from: 'shading-lab/webgpu', family: 'webgpu' },
  { label: 'PatternNodeMaterial', name: 'PatternNodeMaterial', from: 'shading-lab/webgpu', family: 'webgpu' },
  { label: 'TextureNodeMaterial', name: 'TextureNodeMaterial', from: 'shading-lab/webgpu', family: 'webgpu' },
  { label: '`shading-lab/webgpu` (`import *`)', name: null, from: 'shading-lab/webgpu', family: 'webgpu' },
  { label: '`shading-lab/tsl` (`import *`)', name: null, from: 'shading-lab/tsl', family: 'webgpu' },
];

/**
 * What a bundle is made of: each library module (its path under dist/) goes to the first group
 * whose pattern matches. The material classes and anything unmatched are "other".
 */
export const GROUPS = [
  // GLSL text: the library's files, their tables, and the shader sources the materials assemble
  { name: 'GLSL', test: /^glsl\/|^materials\/(glslSources|glslChunks)\.js$|Shaders\.js$|Glsl\.js$|\/patternChunk\.js$/ },
  { name: 'TSL', test: /^tsl\/|^webgpu\/(classicLit|gouraud|srgbFog|ClassicLightingModel|ThreeLightingModel)\.js$|^webgpu\/pattern\/(patternCoverage|textureSurface)\.js$/ },
  { name: 'schema', test: /^params\/|^materials\/optionsJSON\.js$|^webgpu\/schemaOptions\.js$/ },
  { name: 'converter', test: /\/convert\/|^webgpu\/convertToPhongModelNode\.js$/ },
  { name: 'light pack', test: /^materials\/lighting\/(lightPack|packLights|packPool|lightTexture|cluster\w*|probeFold|lightFeatures|shadowSlots|lightCountView)\.js$|^webgpu\/(Packed\w*|packableLights)\.js$/ },
  { name: 'programs', test: /^materials\/lighting\/(lightPrograms|backgroundCompile|threeUniforms|sceneEnvironment)\.js$/ },
  { name: 'reference', test: /^reference\// },
  { name: 'other', test: /./ },
];

/** Modules (paths under dist/) a bundle of the family named must never hold: the other family's. */
export const FAMILY_MODULES = {
  webgl: /^(webgpu|tsl)\/|^tsl\.js$|^webgpu\.js$/,
  webgpu: /^glsl\/|^materials\/(\w+Material|glslSources|glslChunks)\.js$|^materials\/lighting\/(LitMaterial|litShaders|shadowShaders|lightPrograms|backgroundCompile)\.js$|^materials\/pattern\//,
};
/** Bare imports a bundle of the family named must never hold (three's core is shared by 'three' and 'three/webgpu'). */
const FAMILY_IMPORTS = { webgl: /^three\/(webgpu|tsl)$/, webgpu: null };

function consumerSource(name, from = 'shading-lab') {
  // The import is used, so a bundler cannot drop it; nothing else is kept alive.
  return name ? `import { ${name} } from '${from}';\nconsole.log(${name});\n` : `import * as lib from '${from}';\nconsole.log(lib);\n`;
}

/** Bundles one consumer (in a folder from consumerDir); returns the minified code. */
export async function bundle(name, workDir, from = 'shading-lab') {
  return (await bundleChunk(name, workDir, from)).code;
}

/** Bundles one consumer; returns Rollup's output chunk (code, modules with their rendered code, imports). */
export async function bundleChunk(name, workDir, from = 'shading-lab') {
  const entry = join(workDir, `${(from + '-' + (name ?? 'all')).replace(/\W/g, '_')}.js`);
  writeFileSync(entry, consumerSource(name, from));
  const result = await build({
    configFile: false,
    root: workDir,
    logLevel: 'silent',
    build: {
      write: false,
      minify: 'esbuild',
      target: 'es2022',
      lib: { entry, formats: ['es'], fileName: () => 'out.js' },
      rollupOptions: { external: (id) => id === 'three' || id.startsWith('three/') },
    },
  });
  const chunks = (Array.isArray(result) ? result : [result]).flatMap((r) => r.output).filter((o) => o.type === 'chunk');
  // The consumer imports statically, so Rollup writes one chunk; a second would go uncounted.
  if (chunks.length !== 1) throw new Error(`${from} ${name ?? '*'}: ${chunks.length} chunks, expected 1`);
  const [chunk] = chunks;
  if (/class WebGLRenderer/.test(chunk.code)) throw new Error('three was bundled in; it should be external');
  return chunk;
}

const gz = (text) => gzipSync(text, { level: 9 }).length;

/** The library modules (paths under dist/) in a chunk, with their rendered (unminified) code. */
function libraryModules(chunk) {
  const dist = `${join(ROOT, 'dist')}/`;
  return Object.entries(chunk.modules)
    .map(([id, m]) => ({ path: id.replace(/\\/g, '/').replace(/\?.*$/, ''), code: m.code ?? '' }))
    .filter((m) => m.path.startsWith(dist) && m.code.length > 0)
    .map((m) => ({ ...m, path: m.path.slice(dist.length) }));
}

/**
 * The minified and gzip sizes of one consumer's bundle in bytes, and per group (GROUPS) an
 * estimate of each: Rollup hands over each module's rendered code before esbuild minifies the
 * whole chunk, so a group's share of the minified size is its share of the rendered code, and
 * its share of the gzip size is its share of the sum of the groups' own gzip sizes (each group's
 * rendered code compressed alone). The estimates add up to the totals.
 */
export async function measure(name, workDir, from = 'shading-lab') {
  const chunk = await bundleChunk(name, workDir, from);
  const min = Buffer.byteLength(chunk.code);
  const gzip = gz(chunk.code);
  const modules = libraryModules(chunk);
  const byGroup = GROUPS.map((g) => ({ name: g.name, modules: modules.filter((m) => GROUPS.find((h) => h.test.test(m.path)) === g) }));
  const rendered = byGroup.map((g) => g.modules.reduce((n, m) => n + Buffer.byteLength(m.code), 0));
  const alone = byGroup.map((g) => (g.modules.length ? gz(g.modules.map((m) => m.code).join('\n')) : 0));
  const sumRendered = rendered.reduce((a, b) => a + b, 0) || 1;
  const sumAlone = alone.reduce((a, b) => a + b, 0) || 1;
  const groups = Object.fromEntries(byGroup.map((g, i) => [g.name, { modules: g.modules.length, min: (min * rendered[i]) / sumRendered, gzip: (gzip * alone[i]) / sumAlone }]));
  return { min, gzip, groups, modules: modules.map((m) => m.path), imports: chunk.imports };
}

/** What is wrong with a bundle of the family named: modules or imports of the other family ([] when none). */
export function familyViolations(family, { modules, imports }) {
  return [...modules.filter((p) => FAMILY_MODULES[family].test(p)), ...imports.filter((i) => FAMILY_IMPORTS[family]?.test(i))];
}

/** A consumer folder inside the repository whose node_modules/shading-lab is the repository itself. */
export function consumerDir(name = 'shading-lab-bundle-sizes') {
  const dir = join(ROOT, 'node_modules', '.cache', name);
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(join(dir, 'node_modules'), { recursive: true });
  symlinkSync(ROOT, join(dir, 'node_modules', 'shading-lab'), 'dir');
  writeFileSync(join(dir, 'package.json'), JSON.stringify({ name: 'bundle-size-consumer', private: true, type: 'module' }));
  return dir;
}

const kB = (n) => (n / 1000).toFixed(1);

async function main() {
  if (!args.includes('--no-build')) {
    execFileSync(process.execPath, [join(ROOT, 'node_modules', 'vite', 'bin', 'vite.js'), 'build', '--config', 'vite.lib.config.ts', '--logLevel', 'warn'], { cwd: ROOT, stdio: 'inherit' });
  }
  const pkg = JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8'));
  const entry = join(ROOT, pkg.exports?.['.']?.import ?? pkg.module);
  if (!existsSync(entry)) throw new Error(`${relative(ROOT, entry)} is missing: run without --no-build`);
  const dir = consumerDir();
  const rows = [];
  try {
    for (const c of CASES) rows.push({ ...c, ...(await measure(c.name, dir, c.from)) });
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  const threeVersion = JSON.parse(readFileSync(join(ROOT, 'node_modules', 'three', 'package.json'), 'utf8')).version;
  const viteVersion = JSON.parse(readFileSync(join(ROOT, 'node_modules', 'vite', 'package.json'), 'utf8')).version;
  const bad = rows.flatMap((r) => familyViolations(r.family, r).map((v) => `${r.label}: ${v}`));
  const commit = gitCommit();
  const groupHead = GROUPS.map((g) => g.name);
  const cell = (v) => (v.modules ? kB(v.gzip) : '–');
  const md = [
    '# Bundle sizes',
    '',
    `What a user's bundle holds of shading-lab ${pkg.version} when it imports only the named export`,
    "from the entry named (three external, so three's own size is not counted). Bundled by",
    `Vite ${viteVersion} (Rollup, minified by esbuild, target es2022); gzip level 9. three ${threeVersion}.`,
    '',
    `Made by \`npm run bench:size\` (scripts/bundleSizes.mjs) at ${commit}, Node ${process.version}.`,
    '',
    '| import | from | minified (kB) | gzip (kB) |',
    '| --- | --- | ---: | ---: |',
    ...rows.map((r) => `| ${r.name ? `\`${r.label}\`` : r.label} | \`${r.from ?? 'shading-lab'}\` | ${kB(r.min)} | ${kB(r.gzip)} |`),
    '',
    '## What each is made of (gzip kB, estimated)',
    '',
    "Each library module is put in a group by its path (GROUPS in the script): GLSL (the GLSL files and the shader text the materials assemble), TSL (the node-material shader code), schema (src/params: the options' declarations, validation and JSON), converter (convertToPhongModel), light pack (the packed lights, clusters, shadow slots), programs (specialised programs compiled in the background, three's uniforms), reference (TypeScript twins), other (the material classes and the rest). A group's gzip share is estimated from its own code compressed alone, scaled so that the groups add up to the bundle's gzip size.",
    '',
    `| import | ${groupHead.join(' | ')} |`,
    `| --- | ${groupHead.map(() => '---:').join(' | ')} |`,
    ...rows.map((r) => `| ${r.name ? `\`${r.label}\`` : r.label} | ${groupHead.map((g) => cell(r.groups[g])).join(' | ')} |`),
    '',
    '## Each side pays nothing for the other',
    '',
    "A bundle of the WebGL entry ('shading-lab') holds no module of src/webgpu or src/tsl and imports neither three/webgpu nor three/tsl; a bundle of a WebGPU entry holds no GLSL, no GLSL material class and no WebGL program code (three's core is both sides' import: 'three' and 'three/webgpu' share it).",
    '',
    bad.length ? `**Violations:** ${bad.join('; ')}` : `Checked for every row above: none found.`,
    '',
  ].join('\n');
  mkdirSync(dirname(OUT), { recursive: true });
  // A "## History" section written by hand (earlier figures and what changed them) is kept.
  const previous = existsSync(OUT) ? readFileSync(OUT, 'utf8') : '';
  const history = previous.indexOf('\n## History');
  writeFileSync(OUT, history >= 0 ? `${md}\n${previous.slice(history + 1)}` : md);
  process.stdout.write(md);
  if (args.includes('--json')) process.stdout.write(`${JSON.stringify(rows.map(({ modules, ...r }) => r))}\n`);
  if (args.includes('--modules')) for (const r of rows) process.stdout.write(`${r.label}: ${r.modules.join(' ')}\n`);
  if (bad.length) {
    console.error(`bundleSizes: one side pulls in the other: ${bad.join('; ')}`);
    process.exitCode = 1;
  }
}

/** The commit measured, with "+changes" when the working tree differs from it. */
function gitCommit() {
  try {
    const head = execFileSync('git', ['rev-parse', '--short', 'HEAD'], { cwd: ROOT, encoding: 'utf8' }).trim();
    const dirty = execFileSync('git', ['status', '--porcelain', '--untracked-files=no', '--', 'src', 'package.json', 'vite.lib.config.ts'], { cwd: ROOT, encoding: 'utf8' }).trim();
    return dirty ? `${head}+changes` : head;
  } catch {
    return 'an unknown commit';
  }
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  main().catch((e) => {
    console.error(e);
    process.exit(1);
  });
}

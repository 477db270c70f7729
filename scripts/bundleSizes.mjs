#!/usr/bin/env node
// What a user's bundle pays for shading-lab: for each import below, a consumer module that
// imports only that from 'shading-lab' (resolved by name, through package.json "exports" and
// "sideEffects", as a user's bundler resolves it) is bundled by Vite (Rollup, minified by
// esbuild) with three left external. The minified and gzip sizes go to
// bench/results/bundle-sizes.md (or the file given by --out).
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

/** What the consumer imports: a name, or null for everything (import * and use it all). */
export const CASES = [
  { label: 'PhongModelMaterial', name: 'PhongModelMaterial' },
  { label: 'PatternMaterial', name: 'PatternMaterial' },
  { label: 'TextureMaterial', name: 'TextureMaterial' },
  { label: 'everything (`import *`)', name: null },
];

function consumerSource(name) {
  // The import is used, so a bundler cannot drop it; nothing else is kept alive.
  return name ? `import { ${name} } from 'shading-lab';\nconsole.log(${name});\n` : `import * as lib from 'shading-lab';\nconsole.log(lib);\n`;
}

/** Bundles one consumer (in a folder from consumerDir); returns the minified code. */
export async function bundle(name, workDir) {
  const entry = join(workDir, `${name ?? 'all'}.js`);
  writeFileSync(entry, consumerSource(name));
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
  const outputs = (Array.isArray(result) ? result : [result]).flatMap((r) => r.output);
  const code = outputs
    .filter((o) => o.type === 'chunk')
    .map((o) => o.code)
    .join('\n');
  if (/class WebGLRenderer/.test(code)) throw new Error('three was bundled in; it should be external');
  return code;
}

/** The minified size of one consumer's bundle in bytes, raw and gzipped. */
export async function measure(name, workDir) {
  const code = await bundle(name, workDir);
  return { min: Buffer.byteLength(code), gzip: gzipSync(code, { level: 9 }).length };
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
    for (const c of CASES) rows.push({ ...c, ...(await measure(c.name, dir)) });
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  const threeVersion = JSON.parse(readFileSync(join(ROOT, 'node_modules', 'three', 'package.json'), 'utf8')).version;
  const viteVersion = JSON.parse(readFileSync(join(ROOT, 'node_modules', 'vite', 'package.json'), 'utf8')).version;
  const md = [
    '# Bundle sizes',
    '',
    `What a user's bundle holds of shading-lab ${pkg.version} when it imports only the named export`,
    "from `'shading-lab'` (three external, so three's own size is not counted). Bundled by",
    `Vite ${viteVersion} (Rollup, minified by esbuild, target es2022); gzip level 9. three ${threeVersion}.`,
    '',
    'Made by `node scripts/bundleSizes.mjs`.',
    '',
    '| import | minified (kB) | gzip (kB) |',
    '| --- | ---: | ---: |',
    ...rows.map((r) => `| ${r.name ? `\`${r.label}\`` : r.label} | ${kB(r.min)} | ${kB(r.gzip)} |`),
    '',
  ].join('\n');
  mkdirSync(dirname(OUT), { recursive: true });
  writeFileSync(OUT, md);
  process.stdout.write(md);
  if (args.includes('--json')) process.stdout.write(`${JSON.stringify(rows)}\n`);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  main().catch((e) => {
    console.error(e);
    process.exit(1);
  });
}

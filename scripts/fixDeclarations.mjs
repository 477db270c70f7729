#!/usr/bin/env node
// After `tsc -p tsconfig.build.json`: makes dist/types/**/*.d.ts resolvable under every
// moduleResolution a user may have (node16, nodenext, bundler). tsc writes the relative
// specifiers as the sources have them ('./x', './lighting/index'), which nodenext and node16
// reject in an ES module package ("Relative import paths need explicit file extensions").
// Each one is rewritten to the file it names: './x.js' (for x.d.ts) or './x/index.js' (for
// x/index.d.ts). It fails, naming the file, on what a user could not resolve:
//   - a relative specifier that names no declaration file,
//   - a Vite-only specifier ('…?raw', '….glsl') leaked into a declaration,
//   - a bare import of anything but three (the package's only dependency, a peer).
//
//   node scripts/fixDeclarations.mjs [dir]     default: dist/types
import { existsSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');

/** Bare specifiers the declarations may import: what package.json makes the user have. */
const ALLOWED_BARE = [/^three$/, /^three\//];

// `from '…'`, `import '…'`, `import('…')` (inferred types), `export … from '…'`.
const SPECIFIER = /(\bfrom\s*|\bimport\s*\(\s*|\bimport\s+)(['"])([^'"\n]+)\2/g;

function declarationFiles(dir) {
  const out = [];
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...declarationFiles(path));
    else if (name.endsWith('.d.ts')) out.push(path);
  }
  return out;
}

/** The specifier that names the declaration file `spec` means, from `fromDir`; null if none. */
function resolveRelative(fromDir, spec) {
  const base = resolve(fromDir, spec.replace(/\.js$/, ''));
  if (existsSync(`${base}.d.ts`)) return spec.endsWith('.js') ? spec : `${spec}.js`;
  if (existsSync(join(base, 'index.d.ts'))) return `${spec.replace(/\/$/, '')}/index.js`;
  return null;
}

/** Rewrites every .d.ts under `dir` in place; returns the counts, throws listing every problem. */
export function fixDeclarations(dir = join(ROOT, 'dist', 'types')) {
  if (!existsSync(dir)) throw new Error(`${dir} does not exist: run tsc -p tsconfig.build.json first`);
  const problems = [];
  let rewritten = 0;
  const files = declarationFiles(dir);
  for (const file of files) {
    const where = relative(ROOT, file);
    const text = readFileSync(file, 'utf8');
    const next = text.replace(SPECIFIER, (whole, lead, quote, spec) => {
      if (spec.includes('?') || /\.(glsl|vert|frag)$/.test(spec)) {
        problems.push(`${where}: imports '${spec}', a bundler-only module a user's TypeScript cannot resolve`);
        return whole;
      }
      if (!spec.startsWith('.')) {
        if (!ALLOWED_BARE.some((re) => re.test(spec))) problems.push(`${where}: imports '${spec}', which is not a dependency of the package (only three is)`);
        return whole;
      }
      const fixed = resolveRelative(dirname(file), spec);
      if (fixed === null) {
        problems.push(`${where}: '${spec}' names no declaration file`);
        return whole;
      }
      if (fixed !== spec) rewritten++;
      return `${lead}${quote}${fixed}${quote}`;
    });
    if (/^\/\/\/ <reference types=/m.test(next)) problems.push(`${where}: has a /// <reference types> a user may not have`);
    if (next !== text) writeFileSync(file, next);
  }
  if (problems.length) throw new Error(`declarations a user could not resolve:\n  ${problems.join('\n  ')}`);
  return { files: files.length, rewritten };
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  try {
    const dir = process.argv[2] ? resolve(process.argv[2]) : undefined;
    const { files, rewritten } = fixDeclarations(dir);
    console.log(`fixDeclarations: ${files} declaration files, ${rewritten} relative specifiers given their file`);
  } catch (e) {
    console.error(e instanceof Error ? e.message : e);
    process.exit(1);
  }
}

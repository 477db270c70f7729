// The layers: src (the library and the lab) imports none of test, bench or tools; tools (the
// browser tooling and the CLI) imports src and itself only; test and bench each import src and
// tools but never each other. Every import form is read from the syntax tree, so a re-export,
// a dynamic import() or an import.meta.glob counts as much as an import statement.
import { readdirSync, readFileSync } from 'node:fs';
import { join, posix, relative, sep } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';
import { REPO_ROOT } from '../../tools/browser/server';

const LAYERS = ['src', 'test', 'bench', 'tools'] as const;
type Layer = (typeof LAYERS)[number];

/** What each layer may not import. */
const FORBIDDEN: Record<Layer, Layer[]> = {
  src: ['test', 'bench', 'tools'],
  tools: ['test', 'bench'],
  test: ['bench'],
  bench: ['test'],
};

interface Import {
  specifier: string;
  line: number;
}

/** The static part of a module specifier: a template literal up to its first `${`. */
function specifierText(node: ts.Node): string | null {
  if (ts.isStringLiteralLike(node)) return node.text;
  if (ts.isTemplateExpression(node)) return node.head.text;
  return null;
}

/** Every module specifier the file names: import/export … from, import(), import type, import.meta.glob. */
export function importsOf(fileName: string, source: string): Import[] {
  const file = ts.createSourceFile(fileName, source, ts.ScriptTarget.Latest, true, ts.ScriptKind.TS);
  const found: Import[] = [];
  const add = (node: ts.Node | undefined) => {
    const text = node && specifierText(node);
    if (node && text !== null && text !== undefined) found.push({ specifier: text, line: file.getLineAndCharacterOfPosition(node.getStart()).line + 1 });
  };
  const visit = (node: ts.Node): void => {
    if (ts.isImportDeclaration(node) || ts.isExportDeclaration(node)) add(node.moduleSpecifier);
    else if (ts.isImportEqualsDeclaration(node) && ts.isExternalModuleReference(node.moduleReference)) add(node.moduleReference.expression);
    else if (ts.isImportTypeNode(node) && ts.isLiteralTypeNode(node.argument)) add(node.argument.literal);
    else if (ts.isCallExpression(node)) {
      const callee = node.expression;
      const isDynamicImport = callee.kind === ts.SyntaxKind.ImportKeyword;
      const isGlob = ts.isPropertyAccessExpression(callee) && callee.name.text === 'glob' && ts.isMetaProperty(callee.expression);
      if (isDynamicImport) add(node.arguments[0]);
      if (isGlob) {
        const patterns = node.arguments[0];
        if (patterns && ts.isArrayLiteralExpression(patterns)) patterns.elements.forEach(add);
        else add(patterns);
      }
    }
    ts.forEachChild(node, visit);
  };
  visit(file);
  return found;
}

/** The layer a repository-relative path lies in, or null outside the four. */
function layerOf(path: string): Layer | null {
  const top = path.split('/')[0];
  return (LAYERS as readonly string[]).includes(top) ? (top as Layer) : null;
}

/** Where a specifier points, relative to the repository root (posix); null for a package. */
export function resolveSpecifier(fromFile: string, specifier: string): string | null {
  const bare = specifier.replace(/^!/, '');
  if (bare.startsWith('/')) return posix.normalize(bare.slice(1));
  if (!bare.startsWith('.')) return null;
  return posix.normalize(posix.join(posix.dirname(fromFile), bare));
}

/** One message per forbidden edge: the importing file and line, the specifier and the layers. */
export function forbiddenEdges(files: { path: string; source: string }[]): string[] {
  const out: string[] = [];
  for (const { path, source } of files) {
    const from = layerOf(path);
    if (!from) continue;
    for (const imp of importsOf(path, source)) {
      const target = resolveSpecifier(path, imp.specifier);
      const to = target === null ? null : layerOf(target);
      if (to && FORBIDDEN[from].includes(to)) out.push(`${path}:${imp.line} imports '${imp.specifier}' (${from} → ${to}, not allowed)`);
    }
  }
  return out;
}

function tsFiles(dir: string): string[] {
  const out: string[] = [];
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    if (entry.name.startsWith('.') || entry.name === 'node_modules') continue;
    const full = join(dir, entry.name);
    if (entry.isDirectory()) out.push(...tsFiles(full));
    else if (/\.(ts|mts|tsx)$/.test(entry.name)) out.push(full);
  }
  return out;
}

const repoFiles = () =>
  LAYERS.flatMap((layer) => tsFiles(join(REPO_ROOT, layer))).map((full) => ({
    path: relative(REPO_ROOT, full).split(sep).join('/'),
    source: readFileSync(full, 'utf8'),
  }));

describe('layers', () => {
  it('reads every import form, and flags each forbidden edge with its file, line and specifier', () => {
    const source = [
      "import { a } from '../../test/browser/harness/page';",
      "export { b } from '../../bench/lib/stats';",
      "import type { C } from '../materials/PatternMaterial';",
      "const d = await import(`../../tools/cli/${'flags'}`);",
      "type E = import('../../test/unit/x').E;",
      "import.meta.glob(['../../bench/page/scenes/*.ts', './ok/*.ts']);",
      "import 'three';",
    ].join('\n');
    expect(forbiddenEdges([{ path: 'src/lab/x.ts', source }])).toEqual([
      "src/lab/x.ts:1 imports '../../test/browser/harness/page' (src → test, not allowed)",
      "src/lab/x.ts:2 imports '../../bench/lib/stats' (src → bench, not allowed)",
      "src/lab/x.ts:4 imports '../../tools/cli/' (src → tools, not allowed)",
      "src/lab/x.ts:5 imports '../../test/unit/x' (src → test, not allowed)",
      "src/lab/x.ts:6 imports '../../bench/page/scenes/*.ts' (src → bench, not allowed)",
    ]);
    expect(forbiddenEdges([{ path: 'test/browser/page/scenes/y.ts', source: "export { t } from '../../../../bench/page/scenes/textureBench';" }])).toHaveLength(1);
    expect(forbiddenEdges([{ path: 'bench/lib/z.ts', source: "import { REPO_ROOT } from '../../test/browser/harness/server';" }])).toHaveLength(1);
    expect(forbiddenEdges([{ path: 'tools/cli/w.ts', source: "import { x } from '../../test/unit/x';" }])).toHaveLength(1);
    // Allowed: test and bench into tools and src, tools into src.
    expect(
      forbiddenEdges([
        { path: 'bench/lib/context.ts', source: "import { REPO_ROOT } from '../../tools/browser/server';" },
        { path: 'test/unit/q.ts', source: "import { f } from '../../tools/cli/flags'; import { g } from '../../src/params/schema';" },
        { path: 'tools/cli/main.ts', source: "import type { LabPage } from '../../src/lab/core/page';" },
      ]),
    ).toEqual([]);
  });

  it('the repository has no forbidden edge (src → test/bench/tools, tools → test/bench, test ↔ bench)', () => {
    const files = repoFiles();
    // The walk must see all four layers, and the imports that are allowed must be read.
    for (const layer of LAYERS) expect(files.some((f) => f.path.startsWith(`${layer}/`)), layer).toBe(true);
    const testToTools = files.filter((f) => f.path.startsWith('test/')).flatMap((f) => importsOf(f.path, f.source).map((i) => resolveSpecifier(f.path, i.specifier)));
    expect(testToTools.some((t) => t?.startsWith('tools/'))).toBe(true);
    expect(forbiddenEdges(files)).toEqual([]);
  });

  // The lab is the library's first user: it reaches the materials, textures and GLSL through
  // the public API (src/index.ts, and the twins' src/reference), never by a module's own path.
  // The option machinery (src/params: schemas, URL forms) is shared with the lab on purpose.
  it('the lab uses the materials, textures and GLSL through the public API only', () => {
    const INTERNAL = ['src/materials/', 'src/textures/', 'src/glsl/'];
    const reaching = repoFiles()
      .filter((f) => f.path.startsWith('src/lab/'))
      .flatMap((f) => importsOf(f.path, f.source).map((i) => ({ at: `${f.path}:${i.line}`, target: resolveSpecifier(f.path, i.specifier) ?? '' })))
      .filter(({ target }) => INTERNAL.some((dir) => target.startsWith(dir)))
      .map(({ at, target }) => `${at} imports ${target}`);
    expect(reaching).toEqual([]);
  });

  it('resolves relative and root-relative specifiers against the importing file', () => {
    expect(resolveSpecifier('bench/page/main.ts', '../../tools/page/registerScenes')).toBe('tools/page/registerScenes');
    expect(resolveSpecifier('tools/cli/main.ts', '/src/lab/pages/x/index.ts')).toBe('src/lab/pages/x/index.ts');
    expect(resolveSpecifier('src/a.ts', 'three')).toBeNull();
  });
});

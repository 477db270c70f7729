#!/usr/bin/env node
// The names an entry point exports, as a user sees them: values (classes, functions,
// constants, namespaces) and types (interfaces, type aliases), read by the TypeScript
// checker from the entry file (a .ts source or a built .d.ts).
//
//   npx tsx scripts/apiNames.ts [entry …]     default: src/index.ts; prints counts and names
//   npx tsx scripts/apiNames.ts --json [entry …]
// test/package/api.test.ts holds the package's lists.
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');

export interface ApiNames {
  file: string;
  /** Classes, functions, constants, namespaces: what `import { … }` gives at run time. */
  values: string[];
  /** Interfaces and type aliases (and `export type { … }` of anything). */
  types: string[];
}

/** The sorted export names of each entry. */
export function apiNames(entries: string[]): ApiNames[] {
  const files = entries.map((e) => resolve(ROOT, e));
  const program = ts.createProgram(files, {
    module: ts.ModuleKind.ESNext,
    moduleResolution: ts.ModuleResolutionKind.Bundler,
    target: ts.ScriptTarget.ES2022,
    strict: true,
    skipLibCheck: true,
    noEmit: true,
    types: [],
    allowArbitraryExtensions: true,
  });
  const checker = program.getTypeChecker();
  return files.map((file) => {
    const source = program.getSourceFile(file);
    if (!source) throw new Error(`cannot read ${file}`);
    const moduleSymbol = checker.getSymbolAtLocation(source);
    const values: string[] = [];
    const types: string[] = [];
    for (const symbol of moduleSymbol ? checker.getExportsOfModule(moduleSymbol) : []) {
      const target = symbol.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(symbol) : symbol;
      // `export type { X }` of a class is a type-only name for the user
      const typeOnly = symbol.declarations?.some((d) => ts.isExportSpecifier(d) && (d.isTypeOnly || d.parent.parent.isTypeOnly));
      (target.flags & ts.SymbolFlags.Value && !typeOnly ? values : types).push(symbol.name);
    }
    return { file, values: values.sort(), types: types.sort() };
  });
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const args = process.argv.slice(2);
  const json = args.includes('--json');
  const entries = args.filter((a) => a !== '--json');
  const result = apiNames(entries.length ? entries : ['src/index.ts']);
  if (json) process.stdout.write(`${JSON.stringify(result, null, 2)}\n`);
  else {
    for (const r of result) {
      console.log(`${r.file}: ${r.values.length + r.types.length} names (${r.values.length} values, ${r.types.length} types)`);
      console.log(`  values: ${r.values.join(', ')}`);
      console.log(`  types:  ${r.types.join(', ')}`);
    }
  }
}

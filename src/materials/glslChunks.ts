import { ShaderChunk } from 'three';
import { GLSL_SOURCES } from './glslSources';

// The GLSL library (src/glsl) as three.js shader chunks. Each file is one chunk, named
// sl_<file name> (lighting/blinnSpecular.glsl is `#include <sl_blinnSpecular>`, defining
// slBlinnSpecular); a file states what it needs as `#include <sl_…>` lines, and its include
// guard makes a second inclusion empty, so a shader includes what it calls and three's
// resolver brings the rest, once: no hand-kept dependency order anywhere.

let table: Readonly<Record<string, string>> | null = null;

/**
 * Every library chunk by name (`sl_blinnSpecular` → its source). Built on first use, not at
 * module load: the package has no top-level side effects, so a bundler drops what is unused.
 */
export function shadingLabChunks(): Readonly<Record<string, string>> {
  table ??= Object.freeze(Object.fromEntries(Object.entries(GLSL_SOURCES).map(([file, source]) => [`sl_${file}`, source])));
  return table;
}

let registered = false;

/**
 * Registers every library chunk in three's ShaderChunk, so that `#include <sl_…>` resolves
 * in any ShaderMaterial. Idempotent; a shader of your own calls it once before it is compiled.
 */
export function registerShadingLabChunks(): void {
  if (registered) return;
  registered = true;
  Object.assign(ShaderChunk, shadingLabChunks());
}

const registeredAreas = new WeakSet<object>();

/**
 * Registers the chunks of the named folders only (glslSources' …_SOURCES tables), as
 * registerShadingLabChunks does for all: each material registers what its shaders include,
 * so a bundle of one material holds the GLSL of its own folders and no other. A folder's
 * includes stay within it and the folders it is registered with (test/unit/glslLibrary.test.ts).
 */
export function registerChunks(...areas: Readonly<Record<string, string>>[]): void {
  for (const sources of areas) {
    if (registered || registeredAreas.has(sources)) continue;
    registeredAreas.add(sources);
    for (const [file, source] of Object.entries(sources)) (ShaderChunk as Record<string, string>)[`sl_${file}`] = source;
  }
}

// three's include syntax (WebGLProgram's includePattern), for our chunks only.
const INCLUDE = /^[ \t]*#include +<(sl_\w+)>/;
const OPENS = /^[ \t]*#[ \t]*if/; // #if, #ifdef, #ifndef
const BRANCH = /^[ \t]*#[ \t]*(elif|else)\b/;
const CLOSES = /^[ \t]*#[ \t]*endif\b/;

/**
 * The source with our `#include <sl_…>` chunks inlined (recursively) and three's includes
 * left as they are: what three compiles, readable and editable as one text (the lab's shader
 * editor shows this). Each chunk is written once where that is certain to be equivalent: a
 * chunk already inlined in the same or an enclosing `#if` block of `source` is compiled
 * whenever this line is, so its second include becomes a comment; in a sibling block it is
 * inlined again, and its guard keeps the two from both compiling. Inside a chunk there is no
 * such question: its includes sit at its top, within its own guard, so after any copy of a
 * chunk, it and everything it includes are defined. Unknown `sl_` names throw.
 */
export function expandShadingLabChunks(source: string): string {
  const chunks = shadingLabChunks();
  const scopes: Set<string>[] = [new Set()];
  const inline = (name: string): string => {
    if (scopes.some((s) => s.has(name))) return `// #include <${name}>: inlined above`;
    const text = chunks[name];
    if (text === undefined) throw new Error(`expandShadingLabChunks: no chunk "${name}" in the GLSL library (src/glsl)`);
    scopes[scopes.length - 1].add(name);
    return text.replace(/\n$/, '').split('\n').map((line) => {
      const m = INCLUDE.exec(line);
      return m ? inline(m[1]) : line;
    }).join('\n');
  };
  return source.split('\n').map((line) => {
    const m = INCLUDE.exec(line);
    if (m) return inline(m[1]);
    if (OPENS.test(line)) scopes.push(new Set());
    else if (BRANCH.test(line)) scopes[scopes.length - 1] = new Set();
    else if (CLOSES.test(line) && scopes.length > 1) scopes.pop();
    return line;
  }).join('\n');
}

/** The named chunks (by file name) and everything they include, written out once each: one string. */
export const writtenOut = (names: readonly string[]): string => expandShadingLabChunks(names.map((n) => `#include <sl_${n}>`).join('\n'));

// The GLSL library's discipline (src/glsl, README "The GLSL library"), file by file:
// one function (with its overloads) or one struct per file, named after the file with the
// `sl` prefix; an include guard named after it; a header naming its twin in src/reference;
// dependencies as `#include <sl_…>` lines that resolve; no uniforms, no macros but the guard.
// Mapping rule: file foo.glsl ↔ chunk sl_foo ↔ GLSL slFoo (struct SlFoo) ↔ twin foo (interface Foo).
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { ShaderChunk } from 'three';
import { describe, expect, it } from 'vitest';
import { expandShadingLabChunks, registerShadingLabChunks, shadingLabChunks } from '../../src/materials/glslChunks';
import { GLSL_SOURCES } from '../../src/materials/glslSources';
import * as sources from '../../src/materials/glslSources';
import { AA_GLSL, GROUND_TRUTH_GLSL, LIGHTING_GLSL, PATTERN_GLSL, TEXTURE_GLSL } from '../../src/index';
import { PATTERN_NAMES } from '../../src/reference/pattern/names';
import { REPO_ROOT } from '../../tools/browser/server';

const GLSL_DIR = join(REPO_ROOT, 'src', 'glsl');
const walk = (dir: string): string[] => readdirSync(dir).flatMap((f) => (statSync(join(dir, f)).isDirectory() ? walk(join(dir, f)) : [join(dir, f)]));
const cap = (s: string) => s[0].toUpperCase() + s.slice(1);

interface GlslFile {
  path: string;
  base: string;
  text: string;
  /** The text without `//` comments. */
  code: string;
  functions: string[];
  structs: string[];
  includes: string[];
}

const KEYWORDS = new Set(['if', 'for', 'while', 'switch', 'return', 'else']);
function parse(path: string): GlslFile {
  const text = readFileSync(path, 'utf8');
  const code = text.replace(/\/\/.*$/gm, '');
  const functions = [...code.matchAll(/^[ \t]*(?:(?:highp|mediump|lowp)[ \t]+)?[A-Za-z_]\w*[ \t]+([A-Za-z_]\w*)[ \t]*\([^;{}]*\)[ \t]*\{/gm)].map((m) => m[1]).filter((n) => !KEYWORDS.has(n));
  const structs = [...code.matchAll(/^[ \t]*struct[ \t]+(\w+)/gm)].map((m) => m[1]);
  const includes = [...code.matchAll(/^[ \t]*#include[ \t]+<(\w+)>/gm)].map((m) => m[1]);
  return { path: relative(REPO_ROOT, path), base: path.slice(path.lastIndexOf('/') + 1, -'.glsl'.length), text, code, functions: [...new Set(functions)], structs, includes };
}

const files = walk(GLSL_DIR).filter((p) => p.endsWith('.glsl')).map(parse);
const byBase = new Map(files.map((f) => [f.base, f]));
/** The one name a file defines: slFoo, or SlFoo for a struct. */
const definedName = (f: GlslFile) => f.structs[0] ?? f.functions[0];
const libraryNames = new Map(files.map((f) => [definedName(f), f.base]));

// What library files may read without including it: the materials declare these (the lights'
// uniforms, litShaders.ts) or generate them (slShadowOf from the shadow budget, shadowShaders.ts;
// slPhongUnrolledLights with the light count written in, litShaders.ts).
const MATERIAL_PROVIDED = new Set(['slAmbientLight', 'slHemisphereGradient', 'slProbeQuadratic', 'slLightData', 'slLightCount', 'slShadowOf', 'slPhongUnrolledLights', 'slPhongInlineLights', 'slPhongClusteredLights', 'slLightsEvaluated']);

describe('every file under src/glsl', () => {
  it('is there, with unique file names (the chunk namespace is flat)', () => {
    expect(files.length).toBeGreaterThan(50);
    expect(byBase.size).toBe(files.length);
  });

  for (const f of files) {
    describe(f.path, () => {
      it('defines exactly one function (overloads allowed) or one struct, named sl<FileName> / Sl<FileName>', () => {
        expect(f.functions.length + f.structs.length, `defines ${[...f.functions, ...f.structs].join(', ')}`).toBe(1);
        expect(definedName(f)).toBe(f.structs.length ? `Sl${cap(f.base)}` : `sl${cap(f.base)}`);
      });

      it('has an include guard named after it, around everything but the header', () => {
        const guard = `SL_${f.structs.length ? 'STRUCT' : 'FNC'}_${f.base.toUpperCase()}`;
        const lines = f.code.split('\n').map((l) => l.trim()).filter(Boolean);
        expect([lines[0], lines[1], lines.at(-1)]).toEqual([`#ifndef ${guard}`, `#define ${guard}`, '#endif']);
        // and no other macro: a library file changes nothing around it
        expect(f.code.match(/^[ \t]*#define\b.*$/gm)).toEqual([`#define ${guard}`]);
      });

      it('has a header comment saying what it computes and naming its twin', () => {
        const header = f.text.slice(0, f.text.indexOf('#ifndef'));
        expect(header).toMatch(new RegExp(`^// ${definedName(f)} — \\S`));
        const twin = /^\/\/ Twin: (\w+)(?: \(interface\))? in (src\/reference\/\S+\.ts)$/m.exec(header);
        expect(twin, 'a "// Twin: name in src/reference/….ts" line').not.toBeNull();
        expect(twin![1]).toBe(f.structs.length ? cap(f.base) : f.base);
      });

      it('declares no uniforms: the materials do', () => {
        expect(f.code).not.toMatch(/^[ \t]*uniform\b/m);
      });

      it('includes what it uses, only library chunks, at its top', () => {
        for (const inc of f.includes) expect(byBase.has(inc.replace(/^sl_/, '')) && inc.startsWith('sl_'), `#include <${inc}>`).toBe(true);
        const lines = f.code.split('\n').map((l) => l.trim()).filter(Boolean);
        expect(lines.slice(2, 2 + f.includes.length).every((l) => l.startsWith('#include'))).toBe(true);
        const own = definedName(f);
        const direct = new Set(f.includes.map((i) => definedName(byBase.get(i.slice(3))!)));
        for (const [name] of f.code.matchAll(/\b[sS]l[A-Z]\w*/g)) {
          if (name === own || MATERIAL_PROVIDED.has(name)) continue;
          expect(libraryNames.has(name), `${name} is neither a library name nor provided by the material`).toBe(true);
          expect(direct.has(name), `${name} is used but its file is not included`).toBe(true);
        }
      });

      it('expands alone to its dependencies, each once and before its first use', () => {
        const out = expandShadingLabChunks(`#include <sl_${f.base}>`);
        expect(out).not.toMatch(/^[ \t]*#include/m);
        const defined: string[] = [];
        for (const line of out.split('\n')) {
          const def = /^[ \t]*(?:\w+[ \t]+(sl\w+)[ \t]*\(.*\{|struct[ \t]+(Sl\w+))/.exec(line);
          for (const [name] of line.replace(/\/\/.*$/, '').matchAll(/\b[sS]l[A-Z]\w*/g)) {
            if (libraryNames.has(name) && name !== (def?.[1] ?? def?.[2])) expect(defined, `${name} used before it is defined`).toContain(name);
          }
          if (def) defined.push(def[1] ?? def[2]);
        }
        expect(new Set(defined).size).toBe(defined.length);
      });
    });
  }
});

describe('the chunks', () => {
  it('glslSources.ts lists every file, by its file name, with its text', () => {
    expect(Object.keys(GLSL_SOURCES).sort()).toEqual([...byBase.keys()].sort());
    for (const f of files) expect(GLSL_SOURCES[f.base], f.path).toBe(f.text);
    expect(Object.keys(shadingLabChunks()).sort()).toEqual([...byBase.keys()].map((b) => `sl_${b}`).sort());
    // and each in its folder's record (AA_SOURCES, LIGHTING_SOURCES … of the public API)
    for (const f of files) {
      const folder = f.path.split('/')[2].toUpperCase();
      expect((sources as unknown as Record<string, Record<string, string>>)[`${folder}_SOURCES`][f.base], f.path).toBe(f.text);
    }
  });

  it('the written-out strings (LIGHTING_GLSL …) hold each function once and no include of ours', () => {
    const all = { LIGHTING_GLSL, AA_GLSL, PATTERN_GLSL, GROUND_TRUTH_GLSL, TEXTURE_GLSL };
    for (const [name, text] of Object.entries(all)) {
      expect(text, name).not.toMatch(/^[ \t]*#include <sl_/m);
      const defined = [...text.matchAll(/^\w+ (sl[A-Z]\w*)\(/gm)].map((m) => m[1]);
      expect(new Set(defined).size, name).toBe(defined.length);
    }
    expect(LIGHTING_GLSL).toContain('SlLightSums slPhongSceneLights(');
    expect(PATTERN_GLSL).toContain('float slRingsBox(');
    expect(GROUND_TRUTH_GLSL).toContain('vec2 slPlaneUv(');
    expect(TEXTURE_GLSL).toContain('vec4 slSampleGrad(');
  });

  it("registerShadingLabChunks puts them in three's ShaderChunk, idempotently", () => {
    registerShadingLabChunks();
    registerShadingLabChunks();
    const chunks = ShaderChunk as unknown as Record<string, string>;
    for (const f of files) expect(chunks[`sl_${f.base}`]).toBe(f.text);
  });

  it('every pattern has its four functions: slP, slPBlur, slPFwidth, slPBox', () => {
    for (const p of PATTERN_NAMES) for (const suffix of ['', 'Blur', 'Fwidth', 'Box']) expect(byBase.has(`${p}${suffix}`), `${p}${suffix}.glsl`).toBe(true);
  });
});

describe('expandShadingLabChunks', () => {
  const count = (text: string, s: string) => text.split(s).length - 1;

  it("inlines our chunks, each once where that is certain, and leaves three's includes", () => {
    const out = expandShadingLabChunks('#include <common>\n#include <sl_pulseBox>\n#include <sl_pulseSmooth>\nvoid main() {}');
    expect(out).toMatch(/^#include <common>$/m);
    expect(count(out, 'float slPulseCentre(')).toBe(1); // both need it
    expect(out).toMatch(/^\/\/ #include <sl_pulseCentre>: inlined above$/m);
  });

  it('inlines again in a sibling #if branch (the guard decides), not in a nested one', () => {
    expect(count(expandShadingLabChunks('#ifdef A\n#include <sl_pulse>\n#else\n#include <sl_pulse>\n#endif'), 'float slPulse(')).toBe(2);
    expect(count(expandShadingLabChunks('#ifdef A\n#include <sl_pulse>\n#endif\n#include <sl_pulse>'), 'float slPulse(')).toBe(2);
    expect(count(expandShadingLabChunks('#include <sl_pulse>\n#ifdef A\n#include <sl_pulse>\n#endif'), 'float slPulse(')).toBe(1);
  });

  it('names a chunk it does not know', () => {
    expect(() => expandShadingLabChunks('#include <sl_nothing>')).toThrow(/sl_nothing/);
  });
});

// ── Twins: GLSL slFoo ↔ the function foo exported by src/reference (struct SlFoo ↔ interface Foo).
const REFERENCE = import.meta.glob<Record<string, unknown>>('../../src/reference/**/*.ts', { eager: true });
const moduleName = (key: string) => key.replace('../../src/reference/', '').replace(/\.ts$/, '');
// The modules that define things (the index files only re-export them).
const modules = new Map(Object.entries(REFERENCE).map(([k, m]) => [moduleName(k), m] as const).filter(([name]) => !/(^|\/)index$/.test(name)));

// Exported from src/reference but no GLSL function's twin, each for its reason: a module, or module#name.
const NOT_TWINS: [string[], string][] = [
  [['vec3', 'aa/vec2'], "GLSL's built-ins (dot, mix, step, reflect …), so the twins read like the GLSL"],
  [['output#linearToSRGB', 'output#toSRGB8', 'output#srgbToLinear'], "three's output colour-space conversion (colorspace_fragment) and its inverse, for references and readback"],
  [['lighting/hemisphereIrradiance#hemisphereIrradiance'], "three's HemisphereLight: the spec the folding into slHemisphereAmbient is tested against"],
  [['lighting/phongModel#phongTerms', 'lighting/phongModel#phongColor'], "what the material does with the sums (litShaders.ts, through three's reflectedLight)"],
  [['lighting/lightShape#lightShape'], "which shape slPhongShapedLight is compiled for: read from a packed light on the CPU when a program is chosen"],
  [['lighting/clusterIndex#sliceScaleBias'], "slClusterIndex's sliceScaleBias argument, made on the CPU once per frame from the camera's near and far"],
  [['pattern/coverage'], "the twin of the material's slPatternCoverage (patternChunk.ts, not a library file) and the tests' helpers"],
  [['aa/planeUv#planeUvJacobian', 'texture/image', 'texture/mipLevelFromGradients#maxMipLevel'], 'test helpers: exact derivatives of slPlaneUv, texel data, the length of a mip chain'],
  [['texture/wrap', 'texture/sampleNearest', 'texture/sampleBilinear', 'texture/selectMipLevel', 'texture/boxDownsample'], "models of the sampler hardware, which the sampling functions' twins compose"],
];
const notTwins = new Set(NOT_TWINS.flatMap(([keys]) => keys));

const exportedFunctions = (name: string) => Object.entries(modules.get(name) ?? {}).filter(([, v]) => typeof v === 'function').map(([k]) => k);

describe('twins (src/reference)', () => {
  for (const f of files) {
    it(`${definedName(f)}'s twin is exported where its header says`, () => {
      const [, twin, path] = /^\/\/ Twin: (\w+)(?: \(interface\))? in src\/reference\/(\S+)\.ts$/m.exec(f.text)!;
      expect(modules.has(path), `src/reference/${path}.ts`).toBe(true);
      if (f.structs.length) expect(readFileSync(join(REPO_ROOT, 'src/reference', `${path}.ts`), 'utf8')).toMatch(new RegExp(`export interface ${twin}\\b`));
      else expect(exportedFunctions(path)).toContain(twin);
    });
  }

  it('no twin is orphaned: every exported function has its GLSL function, or is listed as not a twin', () => {
    const orphans: string[] = [];
    for (const name of modules.keys()) {
      if (notTwins.has(name)) continue;
      for (const fn of exportedFunctions(name)) if (!byBase.has(fn) && !notTwins.has(`${name}#${fn}`)) orphans.push(`${name}#${fn}`);
    }
    expect(orphans).toEqual([]);
  });

  it('the list of non-twins is exact: each entry exists and is not a twin after all', () => {
    for (const key of notTwins) {
      const [name, fn] = key.split('#');
      expect(modules.has(name), key).toBe(true);
      const fns = fn ? [fn] : exportedFunctions(name);
      if (fn) expect(exportedFunctions(name), key).toContain(fn);
      for (const f of fns) expect(byBase.has(f), `${name}#${f} has a GLSL function: a twin`).toBe(false);
    }
  });
});

import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { REPO_ROOT } from '../../tools/browser/server';

// The shaders are three's meshphong, chunk for chunk, with three's internal ShaderChunks
// (src/materials/lighting/litShaders.ts): a minor release of three may rename or change
// them, so the peer range is one minor (README, "Install"). The tests must run against a
// three inside that range, or they prove nothing about what users get.

type Version = [number, number, number];

function parseVersion(text: string): Version {
  const m = /^v?(\d+)\.(\d+)\.(\d+)(?:[-+].*)?$/.exec(text.trim());
  if (!m) throw new Error(`not a version: ${text}`);
  return [Number(m[1]), Number(m[2]), Number(m[3])];
}

const compare = (a: Version, b: Version): number => a[0] - b[0] || a[1] - b[1] || a[2] - b[2];

/**
 * Whether `version` satisfies a semver range made of comparators (>=, >, <=, <, =, or none)
 * joined by spaces (and) and `||` (or), with ^ and ~ — what package.json ranges here use.
 * Prereleases are not handled (three has none).
 */
export function satisfies(version: string, range: string): boolean {
  const v = parseVersion(version);
  return range.split('||').some((set) =>
    set
      .trim()
      .split(/\s+/)
      .filter(Boolean)
      .every((comparator) => {
        const m = /^(>=|<=|>|<|=|\^|~)?\s*(.+)$/.exec(comparator);
        if (!m) throw new Error(`not a comparator: ${comparator}`);
        const [, op = '=', rest] = m;
        const w = parseVersion(rest);
        const c = compare(v, w);
        switch (op) {
          case '>=':
            return c >= 0;
          case '>':
            return c > 0;
          case '<=':
            return c <= 0;
          case '<':
            return c < 0;
          case '=':
            return c === 0;
          case '~': // ~1.2.3: >=1.2.3 <1.3.0
            return c >= 0 && compare(v, [w[0], w[1] + 1, 0]) < 0;
          case '^': {
            // ^1.2.3: <2.0.0; ^0.2.3: <0.3.0; ^0.0.3: <0.0.4
            const upper: Version = w[0] > 0 ? [w[0] + 1, 0, 0] : w[1] > 0 ? [0, w[1] + 1, 0] : [0, 0, w[2] + 1];
            return c >= 0 && compare(v, upper) < 0;
          }
        }
        return false;
      }),
  );
}

const readJson = (...path: string[]) => JSON.parse(readFileSync(join(REPO_ROOT, ...path), 'utf8'));

describe('three, the peer dependency', () => {
  const pkg = readJson('package.json');
  const range: string = pkg.peerDependencies.three;

  it('the range check works', () => {
    expect(satisfies('0.187.0', '>=0.187.0 <0.188.0')).toBe(true);
    expect(satisfies('0.187.9', '>=0.187.0 <0.188.0')).toBe(true);
    expect(satisfies('0.186.2', '>=0.187.0 <0.188.0')).toBe(false);
    expect(satisfies('0.188.0', '>=0.187.0 <0.188.0')).toBe(false);
    expect(satisfies('0.187.4', '^0.187.0')).toBe(true);
    expect(satisfies('0.188.0', '^0.187.0')).toBe(false);
    expect(satisfies('1.2.9', '~1.2.3 || 2.0.0')).toBe(true);
    expect(satisfies('2.0.0', '~1.2.3 || 2.0.0')).toBe(true);
    expect(satisfies('1.3.0', '~1.2.3 || 2.0.0')).toBe(false);
  });

  it('is pinned to one minor release of three', () => {
    expect(range).toMatch(/^>=0\.(\d+)\.0 <0\.(\d+)\.0$/);
    const [, lo, hi] = /^>=0\.(\d+)\.0 <0\.(\d+)\.0$/.exec(range)!;
    expect(Number(hi)).toBe(Number(lo) + 1);
  });

  it('the installed three is inside the peerDependencies range', () => {
    const installed: string = readJson('node_modules', 'three', 'package.json').version;
    expect(satisfies(installed, range), `three ${installed} is outside "${range}": the shaders use three's internal ShaderChunks of that minor`).toBe(true);
  });

  it("the installed @types/three is for the same minor, and the devDependency ranges stay inside the peer's", () => {
    const types: string = readJson('node_modules', '@types', 'three', 'package.json').version;
    const [lo] = /\d+\.\d+\.\d+/.exec(range)!;
    expect(satisfies(types.replace(/^(\d+\.\d+)\.\d+.*/, '$1.0'), range), `@types/three ${types}`).toBe(true);
    expect(pkg.devDependencies.three).toBe(`^${lo}`);
  });
});

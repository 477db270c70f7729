// PatternNodeMaterial takes PatternMaterial's options (one schema, src/params/pattern.ts): the
// same defaults, the same errors (naming the option, the value and what is allowed), the same
// JSON block, and clones and JSON that round-trip every option.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, type HarnessPage } from './harness/page';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness('/test/browser/webgpu-pattern/index.html');
});
afterAll(async () => h?.close());

const same = (gl: string, node: string) => node.replaceAll('PatternNodeMaterial', 'PatternMaterial') === gl;

describe('PatternNodeMaterial options are PatternMaterial’s', () => {
  it('bad options give the same errors, naming the option and what is allowed', async () => {
    const bad = [
      { pattern: 'zebra' },
      { antialias: 'msaa' },
      { frequency: 0 },
      { frequency: 'ten' },
      { width: 1.5 },
      { samples: 2.5 },
      { samples: 9 },
      { blur: -1 },
      { color1: 'not a colour' },
      { lit: 'yes' },
      { frequncy: 10 },
      { color: 'red', diffuse: 'blue' },
      { side: 7 },
    ];
    const results = await h.call<{ gl: string; node: string }[]>('patternNodeErrors', bad);
    results.forEach((r, i) => {
      const key = Object.keys(bad[i])[0];
      expect(r.gl, `PatternMaterial rejects ${JSON.stringify(bad[i])}`).not.toBe('no error');
      expect(r.node, 'names the option').toContain(key === 'color' ? 'color' : key);
      expect(r.node).toContain('PatternNodeMaterial');
      expect(same(r.gl, r.node), `the same message as PatternMaterial's:\n${r.gl}\n${r.node}`).toBe(true);
    });
  });

  it('property assignments are validated the same way', async () => {
    const results = await h.call<{ gl: string; node: string }[]>('patternNodeSetErrors', [
      { name: 'frequency', value: -3 },
      { name: 'antialias', value: 'fxaa' },
      { name: 'width', value: Number.NaN },
    ]);
    for (const r of results) {
      expect(r.node).not.toBe('no error');
      expect(same(r.gl, r.node), `${r.gl}\n${r.node}`).toBe(true);
    }
  });

  it('defaults, options, JSON, clone and fromJSON match and round-trip', async () => {
    const options = { pattern: 'rings', antialias: 'supersample', samples: 5, frequency: 17.5, width: 0.3, blur: 0.2, color1: '#123456', color2: '#abcdef', side: 2 };
    const r = await h.call<Record<string, any>>('patternNodeRoundTrips', options);
    expect(r.defaults.node).toEqual(r.defaults.gl);
    expect(r.options.node).toEqual(r.options.gl);
    expect(r.options.node).toMatchObject({ pattern: 'rings', antialias: 'supersample', samples: 5, frequency: 17.5, color1: 0x123456 }); // colours as three's Color.toJSON writes them
    expect(r.json.node).toEqual(r.json.gl);
    expect(r.json.type).toBe('PatternNodeMaterial');
    expect(r.clone.isNode).toBe(true);
    expect(r.clone.options).toEqual(r.options.node);
    expect(r.clone.color1, 'the original keeps its colour when the clone’s changes').toBe('#123456');
    expect(r.clone.side, 'three parameters are cloned too').toBe(2);
    expect(r.restored).toEqual(r.options.node);
    expect(r.needsUpdateAfterPattern, 'a program option rebuilds').toBe(true);
  });
});

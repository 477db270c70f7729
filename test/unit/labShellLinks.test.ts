// The shell's demo links and control labels as pure functions (the browser side is in
// test/browser/labShell.test.ts).
import { describe, expect, it } from 'vitest';
import { isModified, resolveDemoLink, withoutDemo } from '../../src/lab/core/demoLink';
import { readableName } from '../../src/lab/core/controlLabel';
import type { Preset } from '../../src/lab/core/page';

const demo: Preset = { id: 'gouraud', title: 'Gouraud', description: 'Per vertex.', state: { 'm.shading': 'vertex', segments: '12' } };

describe('demo links', () => {
  it('a demo alone gives its state, with demo first', () => {
    const link = resolveDemoLink(new URLSearchParams('demo=gouraud'), [demo]);
    expect(link.preset).toBe(demo);
    expect(link.query.toString()).toBe('demo=gouraud&m.shading=vertex&segments=12');
    expect(link.modified).toBe(false);
    expect(link.problems).toEqual([]);
  });

  it('keys beside the demo override its values; repeating a value is no modification', () => {
    const over = resolveDemoLink(new URLSearchParams('demo=gouraud&segments=40&m.shininess=5'), [demo]);
    expect(Object.fromEntries(over.query)).toEqual({ demo: 'gouraud', 'm.shading': 'vertex', segments: '40', 'm.shininess': '5' });
    expect(over.fromLink.toString()).toBe('segments=40&m.shininess=5');
    expect(over.modified).toBe(true);
    expect(resolveDemoLink(new URLSearchParams('demo=gouraud&segments=12'), [demo]).modified).toBe(false);
  });

  it('an unknown demo is a problem in words, naming the demos there are', () => {
    const link = resolveDemoLink(new URLSearchParams('demo=nope&segments=3'), [demo]);
    expect(link.preset).toBeUndefined();
    expect(link.query.toString()).toBe('segments=3');
    expect(link.problems).toEqual(['URL: no demo "nope" on this page (demos: gouraud); showing the page\'s own state.']);
  });

  it('a URL is modified once it holds more than the demo; leaving the demo writes its values out', () => {
    expect(isModified(new URLSearchParams('demo=gouraud'))).toBe(false);
    expect(isModified(new URLSearchParams('demo=gouraud&segments=40'))).toBe(true);
    expect(withoutDemo(new URLSearchParams('demo=gouraud&segments=40'), demo).toString()).toBe('m.shading=vertex&segments=40');
  });
});

describe('control labels without a schema label', () => {
  it('read the option name as words', () => {
    expect(readableName('specularModel')).toBe('specular model');
    expect(readableName('dir.intensity')).toBe('intensity');
    expect(readableName('piCompensate')).toBe('pi compensate');
    expect(readableName('lodBias')).toBe('lod bias');
    expect(readableName('MSAASamples')).toBe('msaa samples');
  });
});

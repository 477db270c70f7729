// PackedLighting's option: lightCulling takes the WebGL classes' values (LIGHTING_SCHEMA), and
// anything else is refused with an error naming the option, the value and what is allowed.
import { describe, expect, it } from 'vitest';
import { PackedLighting } from '../../src/webgpu/PackedLighting';

describe('PackedLighting options', () => {
  it('defaults lightCulling to auto and keeps what it is given', () => {
    expect(new PackedLighting().lightCulling).toBe('auto');
    expect(new PackedLighting({ lightCulling: 'off' }).lightCulling).toBe('off');
    expect(new PackedLighting({ lightCulling: 'clustered' }).lightCulling).toBe('clustered');
  });

  it('refuses an unknown lightCulling, naming the option, the value and the allowed ones', () => {
    expect(() => new PackedLighting({ lightCulling: 'tiled' as never })).toThrow(/PackedLighting.*lightCulling.*tiled.*auto.*clustered.*off/);
  });
});

// TextureMaterial's options as properties, defines and uniforms, its errors, and the
// rule that sampler options never modify the map you pass.
import { LinearFilter, LinearMipmapLinearFilter, NearestFilter, RepeatWrapping, Texture } from 'three';
import { describe, expect, it } from 'vitest';
import { TextureMaterial } from '../../src/materials/TextureMaterial';
import { OptionError } from '../../src/params/schema';
import { TEXTURE_SCHEMA } from '../../src/params/texture';
import { mipColorTexture } from '../../src/textures/mipColors';
import { checkerboardTexture } from '../../src/textures/checkerboard';

describe('TextureMaterial options', () => {
  it('takes every option at construction and exposes it as a property', () => {
    const map = new Texture();
    const m = new TextureMaterial({ map, lod: 'grad', bias: 1.5, level: 2, gradScale: 3, display: 'level', lit: true, minFilter: 'nearest', wrap: 'mirror', anisotropy: 8, displacementScale: 0.3 });
    expect(m.map).toBe(map);
    expect([m.lod, m.bias, m.level, m.gradScale, m.display, m.lit, m.minFilter, m.wrap, m.anisotropy, m.displacementScale]).toEqual(['grad', 1.5, 2, 3, 'level', true, 'nearest', 'mirror', 8, 0.3]);
    expect(m.defines).toMatchObject({ SL_MAP: '', SL_LOD_GRAD: '', SL_DISPLAY_LEVEL: '', SL_LIT: '' });
    expect('SL_LOD_LEVEL' in m.defines).toBe(false);
    expect(m.uniforms.slBias.value).toBe(1.5);
    expect(m.uniforms.slGradScale.value).toBe(3);
  });

  it('has the defaults of its schema, unlit', () => {
    const m = new TextureMaterial();
    for (const [name, spec] of Object.entries(TEXTURE_SCHEMA)) {
      if (spec.type === 'color' || spec.type === 'list') continue;
      expect((m as unknown as Record<string, unknown>)[name]).toEqual(spec.default);
    }
    expect('SL_LIT' in m.defines).toBe(false);
    expect('SL_MAP' in m.defines).toBe(false);
  });

  it('bias, level and gradScale are uniforms; lod, display, lit and the maps are programs', () => {
    const m = new TextureMaterial();
    const v = m.version;
    m.bias = -2;
    m.level = 3.5;
    m.gradScale = 0.5;
    m.displacementScale = 2;
    expect([m.uniforms.slBias.value, m.uniforms.slLevel.value, m.uniforms.slGradScale.value, m.uniforms.slDisplacementScale.value]).toEqual([-2, 3.5, 0.5, 2]);
    expect(m.version).toBe(v);
    m.lod = 'level';
    expect(m.defines.SL_LOD_LEVEL).toBe('');
    expect(m.version).toBeGreaterThan(v);
    m.lit = true;
    expect(m.defines.SL_LIT).toBe('');
    m.lit = false;
    expect('SL_LIT' in m.defines).toBe(false);
    m.displacementMap = new Texture();
    expect(m.defines.SL_DISPLACEMENT).toBe('');
    expect(m.uniforms.slDisplacementTransform.value).toBe(m.displacementMap.matrix);
  });

  it('samples the map itself unless a sampler option overrides it, and never changes the map', () => {
    const map = checkerboardTexture({ size: 8, checks: 2 });
    const m = new TextureMaterial({ map });
    expect(m.sampledTexture).toBe(map);
    expect(m.uniforms.slMapTransform.value).toBe(map.matrix);
    m.magFilter = 'nearest';
    m.wrap = 'clamp';
    const copy = m.sampledTexture!;
    expect(copy).not.toBe(map);
    expect(copy.source).toBe(map.source);
    expect(copy.magFilter).toBe(NearestFilter);
    expect([map.magFilter, map.minFilter, map.wrapS, map.wrapT]).toEqual([LinearFilter, LinearMipmapLinearFilter, RepeatWrapping, RepeatWrapping]);
    // The uv transform is still the map's own: changing map.offset shows through the copy.
    expect(m.uniforms.slMapTransform.value).toBe(map.matrix);
    m.magFilter = 'map';
    m.wrap = 'map';
    expect(m.sampledTexture).toBe(map);
  });

  it('a new map of another kind gets a copy of its own kind (a DataTexture copy cannot hold an image)', () => {
    const m = new TextureMaterial({ map: checkerboardTexture({ size: 8, checks: 2 }), magFilter: 'nearest' });
    expect((m.sampledTexture as { isDataTexture?: boolean }).isDataTexture).toBe(true);
    const image = new Texture({ width: 4, height: 4 });
    m.map = image;
    expect(m.sampledTexture).not.toBe(image);
    expect((m.sampledTexture as { isDataTexture?: boolean }).isDataTexture).toBeUndefined();
    expect(m.sampledTexture!.source).toBe(image.source);
  });

  it("display 'mipColors' samples a coloured chain of the map's size with the map's sampler", () => {
    const map = checkerboardTexture({ size: 32, checks: 4 });
    map.minFilter = NearestFilter;
    const m = new TextureMaterial({ map, display: 'mipColors' });
    const t = m.sampledTexture!;
    expect(t.mipmaps.length).toBe(mipColorTexture(32).mipmaps.length);
    expect((t.image as { width: number }).width).toBe(32);
    expect(t.minFilter).toBe(NearestFilter);
    expect(m.uniforms.slMaxLevel.value).toBe(5);
  });

  it('clone() carries every option', () => {
    const map = new Texture();
    const m = new TextureMaterial({ map, lod: 'level', level: 2.5, lit: true, wrap: 'repeat', shininess: 9 });
    const c = m.clone();
    expect(c).toBeInstanceOf(TextureMaterial);
    expect([c.map, c.lod, c.level, c.lit, c.wrap, c.shininess]).toEqual([map, 'level', 2.5, true, 'repeat', 9]);
    expect(c.uniforms).not.toBe(m.uniforms);
    expect(c.defines).toMatchObject({ SL_LOD_LEVEL: '', SL_LIT: '' });
  });
});

describe('TextureMaterial errors name the option, the value and what is allowed', () => {
  const bad: [string, unknown, RegExp][] = [
    ['lod', 'trilinear', /'auto', 'level', 'grad'/],
    ['minFilter', 'bilinear', /'nearestMipmapNearest'/],
    ['magFilter', 'linearMipmapLinear', /'nearest', 'linear'/],
    ['wrap', 'clampToEdge', /'clamp', 'repeat', 'mirror'/],
    ['anisotropy', 2.5, /integer/],
    ['anisotropy', 17, /≤ 16/],
    ['anisotropy', -1, /≥ 0/],
    ['bias', Number.NaN, /finite number/],
    ['bias', 20, /≤ 16/],
    ['level', -0.5, /≥ 0/],
    ['gradScale', 0, /> 0/],
    ['display', 'heatmap', /'map', 'mipColors', 'level'/],
    ['lit', 'yes', /true or false/],
    ['map', 'checker.png', /THREE.Texture or null/],
    ['displacementMap', {}, /THREE.Texture or null/],
    ['displacementScale', Infinity, /finite number/],
    ['displacementLevel', -1, /≥ 0/],
  ];
  for (const [name, value, allowed] of bad) {
    it(`${name} = ${String(value)}`, () => {
      const check = (f: () => unknown) => {
        let err: unknown;
        try {
          f();
        } catch (e) {
          err = e;
        }
        expect(err).toBeInstanceOf(OptionError);
        const e = err as OptionError;
        expect(e.option).toBe(name);
        expect(e.message).toContain(`"${name}"`);
        expect(e.message).toMatch(allowed);
      };
      check(() => new TextureMaterial({ [name]: value } as never));
      const m = new TextureMaterial();
      check(() => ((m as unknown as Record<string, unknown>)[name] = value));
    });
  }
  it('an unknown option is refused, with the known ones listed', () => {
    expect(() => new TextureMaterial({ mipmaps: true } as never)).toThrow(/option "mipmaps".*known option: map, magFilter/);
  });
  it('a bad value leaves the material as it was', () => {
    const m = new TextureMaterial({ bias: 1 });
    expect(() => m.setOptions({ bias: 2, lod: 'nope' as never })).toThrow(OptionError);
    expect(m.bias).toBe(1);
    expect(m.lod).toBe('auto');
  });
  it("gives three's shadow pass a displacement bias of 0 (its depth material copies displacementMap, displacementScale and displacementBias)", () => {
    const m = new TextureMaterial({ displacementScale: 0.3 });
    expect((m as unknown as { displacementBias: number }).displacementBias).toBe(0);
    expect(m.displacementScale).toBe(0.3);
  });
});

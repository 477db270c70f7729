import { Color, DataTexture, DoubleSide, FrontSide, PerspectiveCamera, PointLight, Scene, Texture } from 'three';
import { describe, expect, it } from 'vitest';
import { PhongModelMaterial } from '../../src/materials/PhongModelMaterial';
import { OptionError } from '../../src/params/schema';

describe('PhongModelMaterial options', () => {
  it('takes every option at construction and exposes it as a property', () => {
    const m = new PhongModelMaterial({ diffuse: '#ff0000', ambient: 0x00ff00, emissive: [0, 0, 0.5], specular: new Color(1, 1, 1), shininess: 12, specularModel: 'phong', shading: 'vertex', space: 'world', twoSided: true, vertexColors: true });
    expect(m.diffuse.getHex()).toBe(0xff0000);
    expect(m.ambient.getHex()).toBe(0x00ff00);
    expect(m.emissive.b).toBeCloseTo(0.5);
    expect(m.shininess).toBe(12);
    expect(m.specularModel).toBe('phong');
    expect(m.vertexColors).toBe(true);
    expect(m.side).toBe(DoubleSide);
    expect(m.defines).toMatchObject({ SL_SPECULAR_PHONG: '', SL_VERTEX_SHADING: '', SL_WORLD_SPACE: '', SL_TWO_SIDED: '', SL_LIT: '' });
  });

  it('colours and numbers are uniforms: changing them needs no new program', () => {
    const m = new PhongModelMaterial();
    const version = m.version;
    m.diffuse = '#123456' as unknown as Color;
    m.shininess = 99;
    expect((m.uniforms.slDiffuse.value as Color).getHexString()).toBe('123456');
    expect(m.uniforms.slShininess.value).toBe(99);
    expect(m.version).toBe(version);
  });

  it('a colour property can be changed in place, as three’s material.color can', () => {
    const m = new PhongModelMaterial({ diffuse: 0xff0000 });
    m.diffuse.setHex(0x00ff00);
    m.specular.multiplyScalar(0);
    expect((m.uniforms.slDiffuse.value as Color).getHex()).toBe(0x00ff00);
    expect((m.uniforms.slSpecular.value as Color).getHex()).toBe(0);
  });

  it('options that need another program update the defines and needsUpdate', () => {
    const m = new PhongModelMaterial();
    const version = m.version;
    m.specularModel = 'phong';
    expect(m.defines.SL_SPECULAR_PHONG).toBe('');
    expect(m.version).toBeGreaterThan(version);
    m.specularModel = 'blinn';
    expect('SL_SPECULAR_PHONG' in m.defines).toBe(false);
    m.twoSided = false;
    expect(m.side).toBe(FrontSide);
    m.map = new Texture();
    expect(m.defines.SL_MAP).toBe('');
    expect(m.uniforms.slMap.value).toBe(m.map);
    m.map = null;
    expect('SL_MAP' in m.defines).toBe(false);
  });

  it('its ambient colour is its own, not the diffuse one', () => {
    const m = new PhongModelMaterial({ diffuse: 0xff0000 });
    expect(m.ambient.getHex()).toBe(0xffffff);
    m.diffuse = new Color(0x0000ff);
    expect(m.ambient.getHex()).toBe(0xffffff);
  });

  it('clone() and copy() carry every option, with their own uniforms', () => {
    const map = new Texture();
    const m = new PhongModelMaterial({ diffuse: 0x336699, shininess: 7, shading: 'vertex', map, fixedLights: [{ type: 'point', position: [1, 2, 3] }] });
    const c = m.clone();
    expect(c).toBeInstanceOf(PhongModelMaterial);
    expect(c.diffuse.getHex()).toBe(0x336699);
    expect(c.shininess).toBe(7);
    expect(c.shading).toBe('vertex');
    expect(c.map).toBe(map);
    expect(c.fixedLights[0].position.toArray()).toEqual([1, 2, 3]);
    c.diffuse = new Color(0);
    expect(m.diffuse.getHex()).toBe(0x336699);
    expect(c.uniforms.slDiffuse).not.toBe(m.uniforms.slDiffuse);
    expect(c.uniforms.slLightData.value).not.toBe(m.uniforms.slLightData.value);
    expect((c.uniforms.slLightData.value as DataTexture).image.data).not.toBe((m.uniforms.slLightData.value as DataTexture).image.data);
  });

  it('the lights are re-uploaded only when one changed, and their texture goes with dispose()', () => {
    const m = new PhongModelMaterial();
    const scene = new Scene();
    const light = new PointLight(0xffffff, 2, 10, 1.5);
    light.position.set(1, 2, 3);
    scene.add(light);
    const camera = new PerspectiveCamera();
    let frame = 0;
    const draw = () => {
      scene.updateMatrixWorld();
      camera.updateMatrixWorld();
      m.onBeforeRender({ info: { render: { frame: ++frame } } } as never, scene, camera);
    };
    const data = m.uniforms.slLightData.value as DataTexture;
    draw();
    expect(m.uniforms.slLightCount.value).toBe(1);
    expect(Array.from((data.image.data as Float32Array).subarray(0, 8))).toEqual([1, 2, 3, 1.5, 2, 2, 2, 0.1].map(Math.fround));
    const uploaded = data.version;
    draw();
    expect(data.version).toBe(uploaded);
    light.position.x = 4;
    draw();
    expect(data.version).toBe(uploaded + 1);
    let disposed = false;
    data.addEventListener('dispose', () => (disposed = true));
    m.dispose();
    expect(disposed).toBe(true);
  });
});

describe('PhongModelMaterial bad input: the error names the option, the value and what is allowed', () => {
  const cases: [string, Record<string, unknown>, RegExp][] = [
    ['an unknown option', { shinyness: 3 }, /option "shinyness" got 3; allowed: a known option: emissive, ambient/],
    ['a wrong type', { shininess: '30' }, /option "shininess" got "30"; allowed: a finite number ≥ 0/],
    ['NaN', { shininess: NaN }, /option "shininess" got NaN; allowed: a finite number ≥ 0/],
    ['a negative shininess', { shininess: -1 }, /option "shininess" got -1; allowed: a finite number ≥ 0/],
    ['an unknown enum value', { specularModel: 'cook-torrance' }, /option "specularModel" got "cook-torrance"; allowed: one of 'blinn', 'phong'/],
    ['an unknown shading', { shading: 'flat' }, /option "shading" got "flat"; allowed: one of 'fragment', 'vertex'/],
    ['an unknown space', { space: 'object' }, /option "space" got "object"; allowed: one of 'view', 'world'/],
    ['a bad colour string', { diffuse: 'reddish' }, /option "diffuse" got "reddish"; allowed: a colour/],
    ['a colour number out of range', { emissive: 0x1000000 }, /option "emissive" got 16777216; allowed: a colour/],
    ['a non-boolean twoSided', { twoSided: 1 }, /option "twoSided" got 1; allowed: true or false/],
    ['a non-texture map', { map: 'brick.png' }, /option "map" got "brick.png"; allowed: a THREE.Texture or null/],
    ['a bad fixed light type', { fixedLights: [{ type: 'area' }] }, /option "fixedLights\[0\].type" got "area"; allowed: one of 'directional', 'point'/],
    ['a bad fixed light direction', { fixedLights: [{ direction: [0, NaN, 1] }] }, /option "fixedLights\[0\].direction" got \[0, NaN, 1\]/],
    ['an unknown fixed light key', { fixedLights: [{ colour: 'red' }] }, /option "fixedLights\[0\].colour" got "red"; allowed: a known option: type, frame/],
  ];
  for (const [what, options, message] of cases) {
    it(`throws for ${what}`, () => {
      expect(() => new PhongModelMaterial(options as never)).toThrow(OptionError);
      expect(() => new PhongModelMaterial(options as never)).toThrow(message);
    });
  }

  it('a bad property assignment throws and keeps the previous value', () => {
    const m = new PhongModelMaterial({ shininess: 10, specularModel: 'phong' });
    expect(() => {
      m.shininess = -5;
    }).toThrow(/option "shininess" got -5/);
    expect(() => {
      (m as unknown as { specularModel: string }).specularModel = 'nope';
    }).toThrow(/one of 'blinn', 'phong'/);
    expect(m.shininess).toBe(10);
    expect(m.specularModel).toBe('phong');
    expect(m.uniforms.slShininess.value).toBe(10);
  });

  it('setOptions validates all options before applying any', () => {
    const m = new PhongModelMaterial({ shininess: 10 });
    expect(() => m.setOptions({ shininess: 50, space: 'nowhere' })).toThrow(/space/);
    expect(m.shininess).toBe(10);
  });
});

import { Color, DataTexture, DoubleSide, PerspectiveCamera, PointLight, Scene, Texture } from 'three';
import { describe, expect, it } from 'vitest';
import { PhongModelMaterial } from '../../src/materials/PhongModelMaterial';
import { OptionError } from '../../src/params/schema';

// What the renderer calls before each draw, with the least of a renderer.
// (One renderer for every draw: light packs are pooled per renderer.)
const stub = { info: { render: { frame: 1 } }, shadowMap: { enabled: false, type: 1 }, capabilities: { maxTextureSize: 4096 }, extensions: { has: () => false }, properties: { get: () => ({}) }, getRenderTarget: () => null };
const fakeRenderer = (frame = 1) => Object.assign(stub, { info: { render: { frame } } }) as never;
const draw = (m: PhongModelMaterial, scene = new Scene(), camera = new PerspectiveCamera(), frame = 1) => m.onBeforeRender(fakeRenderer(frame), scene, camera);

describe('PhongModelMaterial options', () => {
  it('takes every option at construction and exposes it as a property', () => {
    const m = new PhongModelMaterial({ diffuse: '#ff0000', ambient: 0x00ff00, emissive: [0, 0, 0.5], specular: new Color(1, 1, 1), shininess: 12, specularModel: 'phong', shading: 'vertex', space: 'world', twoSided: true, vertexColors: true });
    expect(m.diffuse.getHex()).toBe(0xff0000);
    expect(m.ambient?.getHex()).toBe(0x00ff00);
    expect(m.emissive.b).toBeCloseTo(0.5);
    expect(m.shininess).toBe(12);
    expect(m.specularModel).toBe('phong');
    expect(m.vertexColors).toBe(true);
    expect(m.side).toBe(DoubleSide);
    expect(m.defines).toMatchObject({ SL_SPECULAR_PHONG: '', SL_VERTEX_SHADING: '', SL_WORLD_SPACE: '', SL_TWO_SIDED: '', SL_LIT: '' });
  });

  it('colours and numbers are uniforms under three’s names: changing them needs no new program', () => {
    const m = new PhongModelMaterial();
    const version = m.version;
    m.diffuse = '#123456' as unknown as Color;
    m.shininess = 99;
    draw(m);
    expect((m.uniforms.diffuse.value as Color).getHexString()).toBe('123456');
    expect(m.uniforms.shininess.value).toBe(99);
    expect(m.version).toBe(version);
  });

  it('a colour property can be changed in place, as three’s material.color can; color and diffuse are one Color', () => {
    const m = new PhongModelMaterial({ color: 0xff0000 });
    expect(m.color).toBe(m.diffuse);
    m.diffuse.setHex(0x00ff00);
    m.specular.multiplyScalar(0);
    m.emissive.setHex(0x808080);
    m.emissiveIntensity = 0.5;
    draw(m);
    expect((m.uniforms.diffuse.value as Color).getHex()).toBe(0x00ff00);
    expect((m.uniforms.specular.value as Color).getHex()).toBe(0);
    expect((m.uniforms.emissive.value as Color).r).toBeCloseTo(new Color(0x808080).r * 0.5, 6);
  });

  it('takes MeshPhongMaterial’s parameters by three’s names, with three’s defaults', async () => {
    const { MeshPhongMaterial, BackSide, Vector2, ObjectSpaceNormalMap } = await import('three');
    const three = new MeshPhongMaterial();
    const ours = new PhongModelMaterial();
    for (const k of ['side', 'transparent', 'opacity', 'alphaTest', 'fog', 'flatShading', 'combine', 'reflectivity', 'refractionRatio', 'bumpScale', 'normalMapType', 'forceSinglePass', 'depthWrite', 'dithering', 'shininess'] as const) {
      expect([k, (ours as never)[k]]).toEqual([k, (three as never)[k]]);
    }
    expect(ours.specular.getHex()).toBe(three.specular.getHex());
    expect(ours.normalScale.equals(three.normalScale)).toBe(true);
    const normalMap = new Texture();
    const m = new PhongModelMaterial({ name: 'brick', side: BackSide, transparent: true, opacity: 0.5, normalMap, normalMapType: ObjectSpaceNormalMap, normalScale: new Vector2(2, 3), userData: { a: 1 } });
    expect([m.name, m.side, m.transparent, m.opacity, m.normalMap, m.normalMapType, m.normalScale.toArray(), m.userData]).toEqual(['brick', BackSide, true, 0.5, normalMap, ObjectSpaceNormalMap, [2, 3], { a: 1 }]);
    expect(() => new PhongModelMaterial({ side: 7 as never })).toThrow(/option "side" got 7; allowed: one of THREE.FrontSide \(0\), THREE.BackSide \(1\), THREE.DoubleSide \(2\)/);
    expect(() => new PhongModelMaterial({ normalMap: 'n.png' as never })).toThrow(/option "normalMap" got "n.png"; allowed: a THREE.Texture or null/);
    expect(() => new PhongModelMaterial({ color: 0xff0000, diffuse: 0xff0000 })).toThrow(/only one of "color" and "diffuse"/);
  });

  it('options that need another program update the defines and needsUpdate', () => {
    const m = new PhongModelMaterial();
    const version = m.version;
    m.specularModel = 'phong';
    expect(m.defines.SL_SPECULAR_PHONG).toBe('');
    expect(m.version).toBeGreaterThan(version);
    m.specularModel = 'blinn';
    expect('SL_SPECULAR_PHONG' in m.defines).toBe(false);
    m.twoSided = true;
    expect(m.side).toBe(DoubleSide);
    const v = m.version;
    m.map = new Texture();
    expect(m.version).toBeGreaterThan(v);
    draw(m);
    expect(m.uniforms.map.value).toBe(m.map);
    m.brdf = 'three';
    expect(m.defines.SL_BRDF_THREE).toBe('');
  });

  it('ambient is null (the diffuse colour) by default, as three has it; a colour makes it the material’s own', () => {
    const m = new PhongModelMaterial({ diffuse: 0xff0000 });
    expect(m.ambient).toBe(null);
    expect('SL_OWN_AMBIENT' in m.defines).toBe(false);
    m.ambient = new Color(0x0000ff);
    expect(m.defines.SL_OWN_AMBIENT).toBe('');
    m.diffuse = new Color(0x00ff00);
    expect(m.ambient.getHex()).toBe(0x0000ff);
    m.ambient = null;
    expect('SL_OWN_AMBIENT' in m.defines).toBe(false);
    expect(() => new PhongModelMaterial({ ambient: 'nope' })).toThrow(/option "ambient" got "nope"; allowed: a colour .* or null/);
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
    expect(c.uniforms.diffuse).not.toBe(m.uniforms.diffuse);
    // fixed lights make a material's light pack its own
    draw(m);
    draw(c);
    expect(c.uniforms.slLightData.value).not.toBe(m.uniforms.slLightData.value);
    expect((c.uniforms.slLightData.value as DataTexture).image.data).not.toBe((m.uniforms.slLightData.value as DataTexture).image.data);
  });

  it('clone() keeps side, transparency and three’s parameters (glTF doubleSided survives)', async () => {
    const { Vector2 } = await import('three');
    const normalMap = new Texture();
    const m = new PhongModelMaterial({ side: DoubleSide, transparent: true, opacity: 0.25, alphaTest: 0.5, normalMap, normalScale: new Vector2(1, -1), emissiveIntensity: 3, userData: { id: 4 } });
    const c = m.clone();
    expect([c.side, c.transparent, c.opacity, c.alphaTest, c.normalMap, c.normalScale.toArray(), c.emissiveIntensity, c.userData]).toEqual([DoubleSide, true, 0.25, 0.5, normalMap, [1, -1], 3, { id: 4 }]);
    expect(c.normalScale).not.toBe(m.normalScale);
  });

  it('toJSON writes the options, not the uniforms and shader text, and MaterialLoader reads it back', async () => {
    const { MaterialLoader } = await import('three');
    MaterialLoader.registerMaterial('PhongModelMaterial', PhongModelMaterial);
    const m = new PhongModelMaterial({ color: 0x336699, ambient: 0x112233, brdf: 'three', specularModel: 'phong', side: DoubleSide, transparent: true, fixedLights: [{ type: 'point', position: [1, 2, 3] }] });
    const json = m.toJSON();
    const text = JSON.stringify(json);
    expect(text.length).toBeLessThan(3000);
    expect(text).not.toContain('void main');
    const back = new MaterialLoader().parse(JSON.parse(text)) as PhongModelMaterial;
    expect(back).toBeInstanceOf(PhongModelMaterial);
    expect([back.color.getHex(), back.ambient?.getHex(), back.brdf, back.specularModel, back.side, back.transparent, back.fixedLights[0].position.toArray()]).toEqual([0x336699, 0x112233, 'three', 'phong', DoubleSide, true, [1, 2, 3]]);
  });

  it('the lights are packed once per scene and frame for every material, and re-uploaded only when one changed', () => {
    const m = new PhongModelMaterial();
    const other = new PhongModelMaterial();
    const scene = new Scene();
    const light = new PointLight(0xffffff, 2, 10, 1.5);
    light.position.set(1, 2, 3);
    scene.add(light);
    const camera = new PerspectiveCamera();
    let frame = 0;
    const drawBoth = () => {
      scene.updateMatrixWorld();
      camera.updateMatrixWorld();
      draw(m, scene, camera, ++frame);
      draw(other, scene, camera, frame);
    };
    drawBoth();
    const data = m.uniforms.slLightData.value as DataTexture;
    expect(other.uniforms.slLightData.value).toBe(data);
    expect(m.uniforms.slLightCount.value).toBe(1);
    expect(Array.from((data.image.data as Float32Array).subarray(0, 8))).toEqual([1, 2, 3, 1.5, 2, 2, 2, 0.1].map(Math.fround));
    const uploaded = data.version;
    drawBoth();
    expect(data.version).toBe(uploaded);
    light.position.x = 4;
    drawBoth();
    expect(data.version).toBe(uploaded + 1);
  });

  it('a material with fixed lights has its own light texture, and dispose() frees it', () => {
    const m = new PhongModelMaterial({ fixedLights: [{ type: 'directional' }] });
    draw(m);
    const data = m.uniforms.slLightData.value as DataTexture;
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
    draw(m);
    expect(m.uniforms.shininess.value).toBe(10);
  });

  it('setOptions validates all options before applying any', () => {
    const m = new PhongModelMaterial({ shininess: 10 });
    expect(() => m.setOptions({ shininess: 50, space: 'nowhere' as never })).toThrow(/space/);
    expect(m.shininess).toBe(10);
  });
});

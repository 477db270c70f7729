// PhongModelNodeMaterial takes PhongModelMaterial's options: the same defaults, the same errors
// (but for the class's name) for the same bad input, and clone / copy / toJSON / fromJSON round
// trips of every option. Node only: no renderer is needed to construct a material.
import { BackSide, BoxGeometry, Color, DoubleSide, MaterialLoader, Mesh, ObjectLoader, Texture } from 'three';
import { describe, expect, it } from 'vitest';
import { PhongModelMaterial } from '../../src/materials/PhongModelMaterial';
import { PhongModelNodeMaterial } from '../../src/webgpu/PhongModelNodeMaterial';

const errorOf = (f: () => unknown): string => {
  try {
    f();
  } catch (e) {
    return (e as Error).message;
  }
  return 'no error';
};

const BAD: unknown[] = [
  { shininess: -1 },
  { shininess: 'high' },
  { specularModel: 'cook-torrance' },
  { brdf: 'ggx' },
  { shading: 'pixel' },
  { diffuse: 'not a colour' },
  { color: 0xff0000, diffuse: 0x00ff00 },
  { ambient: {} },
  { twoSided: 1 },
  { map: 'texture.png' },
  { fixedLights: [{ type: 'area' }] },
  { fixedLights: [{ intensity: -2 }] },
  { colour: 0xffffff },
  { side: 7 },
  { normalScale: 3 },
  5,
  [{ shininess: 1 }],
];

describe('PhongModelNodeMaterial: the options of PhongModelMaterial', () => {
  it.each(BAD.map((b) => [JSON.stringify(b), b]))('refuses %s as PhongModelMaterial does', (_, bad) => {
    const gl = errorOf(() => new PhongModelMaterial(bad as never));
    const node = errorOf(() => new PhongModelNodeMaterial(bad as never));
    expect(gl).not.toBe('no error');
    expect(node).toBe(gl.replaceAll('PhongModelMaterial', 'PhongModelNodeMaterial'));
  });

  it('refuses a bad value set on a property, and keeps the last good one', () => {
    const m = new PhongModelNodeMaterial({ shininess: 12 });
    expect(() => ((m as unknown as { shininess: number }).shininess = -3)).toThrow(/PhongModelNodeMaterial: option "shininess" got -3/);
    expect(m.shininess).toBe(12);
    expect(() => m.setOptions({ specularModel: 'x' } as never)).toThrow(/specularModel/);
    expect(m.specularModel).toBe('blinn');
  });

  it('has the same defaults', () => {
    const gl = new PhongModelMaterial();
    const node = new PhongModelNodeMaterial();
    expect(node.toJSON().shadingLab).toEqual((gl.toJSON() as unknown as { shadingLab: unknown }).shadingLab);
    expect(node.side).toBe(gl.side);
  });

  it("is what three's nodes read: color is diffuse, and three's parameters by three's names", () => {
    const m = new PhongModelNodeMaterial({ color: 0x336699, specular: 0x222222, shininess: 7, emissive: 0x010203, side: BackSide, opacity: 0.5, transparent: true });
    expect(m.color.getHex()).toBe(0x336699);
    expect((m.diffuse as Color).getHex()).toBe(0x336699);
    expect(m.specular.getHex()).toBe(0x222222);
    expect([m.shininess, m.side, m.opacity, m.transparent]).toEqual([7, BackSide, 0.5, true]);
    m.color = new Color(0x00ff00) as never;
    expect((m.diffuse as Color).getHex()).toBe(0x00ff00);
    expect(new PhongModelNodeMaterial({ twoSided: true }).side).toBe(DoubleSide);
  });

  it('marks a program option as needing a new shader, and a colour as not', () => {
    const m = new PhongModelNodeMaterial();
    const v = m.version;
    m.diffuse = new Color(0x123456) as never;
    expect(m.version).toBe(v);
    m.specularModel = 'phong' as never;
    expect(m.version).toBe(v + 1);
  });

  const OPTIONS = {
    emissive: 0x112233,
    ambient: 0x445566,
    diffuse: 0x778899,
    specular: 0xaabbcc,
    shininess: 64,
    brdf: 'three',
    specularModel: 'phong',
    shading: 'fragment',
    space: 'world',
    twoSided: true,
    vertexColors: true,
    fixedLights: [{ type: 'point', frame: 'world', position: [1, 2, 3], color: '#ff8800', intensity: 2, distance: 5, decay: 1 }],
    opacity: 0.25,
    transparent: true,
  } as const;

  it('round-trips every option through clone, copy and toJSON / fromJSON', () => {
    const map = new Texture();
    const m = new PhongModelNodeMaterial({ ...OPTIONS, map } as never);
    const want = m.toJSON().shadingLab;
    const json = JSON.parse(JSON.stringify(m.toJSON()));
    const loaded = new PhongModelNodeMaterial().fromJSON(json, { [map.uuid]: map });
    for (const other of [m.clone(), new PhongModelNodeMaterial().copy(m), loaded]) {
      expect(other).toBeInstanceOf(PhongModelNodeMaterial);
      expect(other.toJSON().shadingLab).toEqual(want);
      expect([other.opacity, other.transparent, other.side, other.map]).toEqual([0.25, true, DoubleSide, map]);
    }
    expect(json.type).toBe('PhongModelNodeMaterial');
  });

  it('refuses tampered JSON, naming the field, and is left as it was', () => {
    const m = new PhongModelNodeMaterial({ shininess: 9 });
    const json = JSON.parse(JSON.stringify(new PhongModelNodeMaterial().toJSON()));
    json.shadingLab.shininess = -1;
    expect(() => m.fromJSON(json, {})).toThrow(/shadingLab\.shininess/);
    expect(m.shininess).toBe(9);
  });

  it("is read back by three's MaterialLoader and ObjectLoader once registered under its type", async () => {
    const m = new PhongModelNodeMaterial({ ...OPTIONS, name: 'surface' } as never);
    const want = m.toJSON().shadingLab;
    expect(m.type).toBe('PhongModelNodeMaterial');
    MaterialLoader.registerMaterial(m.type, PhongModelNodeMaterial);
    const viaMaterialLoader = new MaterialLoader().parse(JSON.parse(JSON.stringify(m.toJSON())));
    const mesh = new Mesh(new BoxGeometry(), m);
    const viaObjectLoader = ((await new ObjectLoader().parseAsync(JSON.parse(JSON.stringify(mesh.toJSON())))) as Mesh).material;
    for (const loaded of [viaMaterialLoader, viaObjectLoader] as PhongModelNodeMaterial[]) {
      expect(loaded).toBeInstanceOf(PhongModelNodeMaterial);
      expect(loaded.toJSON().shadingLab).toEqual(want);
      // three's own fields, uuid and name among them, come back too (three's reader, not setOptions)
      expect([loaded.uuid, loaded.name, loaded.opacity, loaded.side]).toEqual([m.uuid, 'surface', 0.25, DoubleSide]);
    }
  });
});

// The library's validation, closed (issue 18, part 5): each hole that was found is a case here.
// Each error must be an OptionError that names the option (or the JSON field), the value (cut)
// and what is allowed; never a TypeError from inside the library.
import { Color, DataTexture, DoubleSide, MaterialLoader, Texture } from 'three';
import { describe, expect, it } from 'vitest';
import { PatternMaterial } from '../../src/materials/PatternMaterial';
import { PatternGroundTruthMaterial } from '../../src/materials/pattern/PatternGroundTruthMaterial';
import { PhongModelMaterial } from '../../src/materials/PhongModelMaterial';
import { TextureMaterial } from '../../src/materials/TextureMaterial';
import { PHONG_MODEL_SCHEMA } from '../../src/params/lighting';
import { OptionError } from '../../src/params/schema';
import { readQuery } from '../../src/params/url';

type AnyMaterial = PhongModelMaterial | PatternMaterial | TextureMaterial | PatternGroundTruthMaterial;
const CLASSES: [string, new (o?: never) => AnyMaterial][] = [
  ['PhongModelMaterial', PhongModelMaterial as never],
  ['PatternMaterial', PatternMaterial as never],
  ['TextureMaterial', TextureMaterial as never],
  ['PatternGroundTruthMaterial', PatternGroundTruthMaterial as never],
];
for (const [type, cls] of CLASSES) MaterialLoader.registerMaterial(type, cls);

/** The error f throws, which must be an OptionError naming `option`; its message is returned. */
function optionError(f: () => unknown, option: string | RegExp): OptionError {
  let err: unknown;
  try {
    f();
  } catch (e) {
    err = e;
  }
  expect(err, 'an OptionError').toBeInstanceOf(OptionError);
  const e = err as OptionError;
  if (typeof option === 'string') {
    expect(e.option).toBe(option);
    if (option.length <= 80) expect(e.message).toContain(`option ${JSON.stringify(option)} got `);
    else expect(e.message).toContain(`option ${JSON.stringify(option.slice(0, 60))}… (${option.length} characters) got `);
  } else expect(e.option).toMatch(option);
  expect(e.message).toContain('; allowed: ');
  return e;
}

const jsonOf = (m: AnyMaterial) => JSON.parse(JSON.stringify(m.toJSON()));
const load = (json: unknown, textures: Record<string, Texture> = {}) => new MaterialLoader().setTextures(textures).parse(json as never);

describe('null and undefined options are taken as three takes them (no options)', () => {
  for (const [type, cls] of CLASSES) {
    it(`${type}: new ${type}(null), (undefined) and setOptions(null/undefined) give the defaults`, () => {
      const plain = new cls();
      for (const m of [new cls(null as never), new cls(undefined as never)]) {
        expect(m).toBeInstanceOf(cls);
        expect(m.getOptions()).toEqual(plain.getOptions());
        expect(m.setOptions(null as never)).toBe(m);
        m.setOptions(undefined as never);
        expect(m.getOptions()).toEqual(plain.getOptions());
      }
    });
    it(`${type}: options that are not an object (a number, a string, an array) are refused by name`, () => {
      for (const bad of [5, 'shininess', [1, 2], true]) {
        const e = optionError(() => new cls(bad as never), '(options)');
        expect(e.message).toContain('allowed: an object of options, or null or undefined');
      }
    });
  }
});

describe('cyclic and huge values get an error naming the option, in one short line', () => {
  const cyclicArray: unknown[] = [1];
  cyclicArray.push(cyclicArray);
  const cyclicObject: Record<string, unknown> = { a: 1 };
  cyclicObject.self = cyclicObject;
  const cases: [string, unknown][] = [
    ['a cyclic array', cyclicArray],
    ['a cyclic object', cyclicObject],
    ['a 1e6-element array', new Array(1e6).fill(0.5)],
    ['a 1e6-character string', 'x'.repeat(1e6)],
    ['an object of 1e5 keys', Object.fromEntries(Array.from({ length: 1e5 }, (_, i) => [`k${i}`, i]))],
    ['a BigInt', 10n],
    ['a Symbol', Symbol('s'.repeat(1000))],
    ['a deep nest', JSON.parse('['.repeat(1000) + ']'.repeat(1000))],
    ['a revoked Proxy', (() => { const p = Proxy.revocable({}, {}); p.revoke(); return p.proxy; })()],
    ['a Proxy whose every trap throws', new Proxy({}, new Proxy({}, { get: () => () => { throw new TypeError('trap'); } }))],
  ];
  for (const [what, value] of cases) {
    it(`${what} as a colour, a number, a list and a vector`, () => {
      for (const option of ['diffuse', 'shininess', 'fixedLights']) {
        // a short list is refused by its first bad item (fixedLights[0])
        const e = optionError(() => new PhongModelMaterial({ [option]: value } as never), new RegExp(`^${option}(\\[0\\])?$`));
        expect(e.message.length).toBeLessThan(700);
      }
      const e = optionError(() => new PhongModelMaterial({ fixedLights: [{ direction: value }] } as never), 'fixedLights[0].direction');
      expect(e.message.length).toBeLessThan(400);
    });
  }
  it('the 1e6-element array is described by its first items and its length', () => {
    const e = optionError(() => new PhongModelMaterial({ fixedLights: new Array(1e6).fill(0) } as never), 'fixedLights');
    expect(e.message).toMatch(/got \[0, 0, 0, 0, 0, 0, … \(1000000 items\)\]; allowed: an array of at most 8 objects/);
  });
  it('a cyclic value is shown as such; the same object twice is not cyclic', () => {
    expect(optionError(() => new PhongModelMaterial({ diffuse: cyclicArray } as never), 'diffuse').message).toContain('got [1, (cyclic)]');
    const twice = [0, 1];
    expect(optionError(() => new PhongModelMaterial({ diffuse: [twice, twice] } as never), 'diffuse').message).toContain('got [[0, 1], [0, 1]]');
  });
  it('a huge unknown key is cut in the message', () => {
    const key = 'k'.repeat(1e6);
    const e = optionError(() => new PhongModelMaterial({ [key]: 1 } as never), key);
    expect(e.message.length).toBeLessThan(700);
  });
  it('an options object whose keys cannot be read (a Proxy) is an error naming the options', () => {
    const revoked = Proxy.revocable({}, {});
    revoked.revoke();
    const throwing = new Proxy({}, { ownKeys: () => { throw new TypeError('keys'); } });
    for (const options of [revoked.proxy, throwing]) {
      for (const [, cls] of CLASSES) optionError(() => new cls(options as never), '(options)');
    }
  });
  it('a getter that throws is an error naming its option', () => {
    const options = Object.defineProperty({}, 'shininess', { enumerable: true, get: () => { throw new RangeError('no'); } });
    expect(optionError(() => new PhongModelMaterial(options as never), 'shininess').message).toContain('got a value that cannot be read');
  });
});

describe('own-property checks: names of Object.prototype are unknown options', () => {
  const NAMES = ['__proto__', 'constructor', 'toString', 'hasOwnProperty', 'valueOf', 'isPrototypeOf', '__defineGetter__', 'propertyIsEnumerable'];
  for (const name of NAMES) {
    it(`"${name}" from JSON, in every class's constructor and setOptions`, () => {
      const options = JSON.parse(`{${JSON.stringify(name)}: {"shininess": 5, "polluted": true}}`);
      for (const [, cls] of CLASSES) {
        expect(optionError(() => new cls(options), name).message).toContain('allowed: a known option: ');
        expect(optionError(() => new cls().setOptions(options), name).message).toContain('allowed: a known option: ');
      }
      expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    });
  }
  it('a __proto__ key in a fixed light is an unknown key of the light', () => {
    const options = JSON.parse('{"fixedLights": [{"__proto__": {"type": "point"}}]}');
    optionError(() => new PhongModelMaterial(options), 'fixedLights[0].__proto__');
  });
  it('a __proto__ key in the JSON options block is an unknown option', () => {
    const json = jsonOf(new PhongModelMaterial());
    json.shadingLab = JSON.parse('{"__proto__": {"shininess": 5}}');
    optionError(() => load(json), 'shadingLab.__proto__');
  });
});

describe('setParam and getParam validate like the constructor', () => {
  for (const [type, cls] of CLASSES) {
    it(`${type}: an unknown name is an OptionError listing the known options`, () => {
      const m = new cls();
      for (const name of ['nope', '__proto__', 'constructor', 'toString']) {
        expect(optionError(() => m.setParam(name, 1), name).message).toContain('allowed: a known option: ');
        optionError(() => m.getParam(name), name);
      }
    });
  }
  it("setParam takes three's alias color for diffuse, as the constructor does", () => {
    const m = new PhongModelMaterial();
    m.setParam('color', 0x336699);
    expect(m.diffuse.getHex()).toBe(0x336699);
    expect(m.getParam('color')).toBe(m.diffuse);
  });
});

describe('fromJSON checks every field it reads', () => {
  const base = () => jsonOf(new PhongModelMaterial({ fixedLights: [{ type: 'point', position: [1, 2, 3] }] }));
  const cases: [string, (j: Record<string, any>) => void, string, RegExp][] = [
    ['fixedLights: "x"', (j) => (j.shadingLab.fixedLights = 'x'), 'shadingLab.fixedLights', /got "x"; allowed: an array of at most 8 objects/],
    ['fixedLights: [1]', (j) => (j.shadingLab.fixedLights = [1]), 'shadingLab.fixedLights[0]', /got 1; allowed: an object with keys type, frame/],
    ['fixedLights: [null]', (j) => (j.shadingLab.fixedLights = [null]), 'shadingLab.fixedLights[0]', /got null/],
    ['a light with a bad type', (j) => (j.shadingLab.fixedLights[0].type = 'area'), 'shadingLab.fixedLights[0].type', /'directional', 'point'/],
    ['a light with an unknown key', (j) => (j.shadingLab.fixedLights[0].colour = 1), 'shadingLab.fixedLights[0].colour', /a known option: type/],
    ['shininess: "x"', (j) => (j.shadingLab.shininess = 'x'), 'shadingLab.shininess', /a finite number ≥ 0/],
    ['diffuse: "rgb(foo)"', (j) => (j.shadingLab.diffuse = 'rgb(foo)'), 'shadingLab.diffuse', /a colour/],
    ['map: an unknown uuid', (j) => (j.shadingLab.map = 'not-a-uuid'), 'shadingLab.map', /the uuid of a texture given to the loader/],
    ['map: a number', (j) => (j.shadingLab.map = 3), 'shadingLab.map', /the uuid of a texture/],
    ['an unknown option', (j) => (j.shadingLab.shinyness = 3), 'shadingLab.shinyness', /a known option: emissive/],
    ['the block not an object', (j) => (j.shadingLab = 'x'), 'shadingLab', /an object of options/],
    ['the block null', (j) => (j.shadingLab = null), 'shadingLab', /an object of options/],
    ["three's side: 'x'", (j) => (j.side = 'x'), 'side', /one of 0, 1, 2/],
    ["three's opacity: '1'", (j) => (j.opacity = '1'), 'opacity', /a finite number/],
    ["three's blendColor: 'red'", (j) => (j.blendColor = 'red'), 'blendColor', /0xrrggbb number/],
    ["three's normalScale: 'x'", (j) => (j.normalScale = 'x'), 'normalScale', /\[x, y\]/],
    ["three's envMapRotation: [0]", (j) => (j.envMapRotation = [0]), 'envMapRotation', /\[x, y, z\]/],
    ["three's clippingPlanes: [1]", (j) => (j.clippingPlanes = [1]), 'clippingPlanes', /planes/],
    ["three's normalMap: an unknown uuid", (j) => (j.normalMap = 'nope'), 'normalMap', /uuid of a texture/],
    ["three's userData: 3", (j) => (j.userData = 3), 'userData', /a plain object/],
    ['uuid: 5', (j) => (j.uuid = 5), 'uuid', /a string/],
  ];
  for (const [what, tamper, field, allowed] of cases) {
    it(`${what} is an OptionError naming ${field}`, () => {
      const json = base();
      tamper(json);
      expect(optionError(() => load(json), field).message).toMatch(allowed);
      // and the material it was read into is left as it was
      const m = new PhongModelMaterial({ shininess: 7 });
      expect(() => m.fromJSON(json, {})).toThrow(OptionError);
      expect([m.shininess, m.fixedLights.length, m.side]).toEqual([7, 0, 0]);
    });
  }
  it("the shadingLab block is the one source of our options: three's color/shininess fields do not override it", () => {
    const json = jsonOf(new PhongModelMaterial({ color: 0x112233, shininess: 9 }));
    Object.assign(json, { color: 'garbage', emissive: 'x', specular: null, shininess: 'x', vertexColors: 3, map: 'nope', roughness: 'x' });
    const back = load(json) as PhongModelMaterial;
    expect([back.diffuse.getHex(), back.shininess, back.vertexColors, back.map]).toEqual([0x112233, 9, false, null]);
    expect('roughness' in back).toBe(false);
  });
  it('a TextureMaterial with a displacement map round-trips (three wrote displacementBias, which was read-only)', () => {
    const height = new DataTexture(new Uint8Array(4), 1, 1);
    const map = new Texture();
    const m = new TextureMaterial({ map, displacementMap: height, displacementScale: 0.5, side: DoubleSide } as never);
    const back = load(jsonOf(m), { [height.uuid]: height, [map.uuid]: map }) as TextureMaterial;
    expect([back.map, back.displacementMap, back.displacementScale, back.side]).toEqual([map, height, 0.5, DoubleSide]);
  });
});

describe('colour strings are parsed fully', () => {
  const BAD = ['rgb(foo)', 'rgb(1,2)', 'rgb(1,2,3)x', 'rgb(256,0,0)', 'rgb(1.5,0,0)', 'rgb(101%,0%,0%)', 'hsl(0,50,50)', 'hsl(0,150%,50%)', 'rgba(255,0,0,0.5)',
    'hsla(0,50%,50%,0)', 'rgb(1 2 3)', '#ggg', '#12345', '#1234', '#12345678', 'reddish', 'constructor', '__proto__', 'toString', '', '   ', 'cmyk(0,0,0,0)'];
  for (const text of BAD) {
    it(`${JSON.stringify(text)} is an OptionError naming the option (ours and three's blendColor)`, () => {
      const e = optionError(() => new PhongModelMaterial({ diffuse: text }), 'diffuse');
      expect(e.message).toContain('allowed: a colour');
      expect(e.message).toContain('rgb(r, g, b)');
      optionError(() => new PatternMaterial({ color1: text }), 'color1');
      optionError(() => new PhongModelMaterial({ blendColor: text }), 'blendColor');
      const m = new PhongModelMaterial({ diffuse: 0x123456 });
      optionError(() => (m.diffuse = text as never), 'diffuse');
      expect(m.diffuse.getHex()).toBe(0x123456);
    });
  }
  // The oracle is three's own Color.setStyle, for the forms it reads.
  const GOOD = ['#abc', '#AABBCC', 'rgb(10, 20, 30)', 'rgba(10,20,30,1)', 'rgba(10,20,30,1.0)', 'rgb(255,255,255)', 'rgb(10%, 20.5%, 30%)', 'hsl(120, 50%, 25%)',
    'hsl(-120.5, 50%, 25%)', 'hsla(400,100%,50%,1)', 'skyblue', 'rebeccapurple', ' red '];
  for (const text of GOOD) {
    it(`${JSON.stringify(text)} is the colour three reads`, () => {
      const three = new Color(text.trim());
      const ours = new PhongModelMaterial({ diffuse: text, blendColor: text });
      expect(ours.diffuse.toArray().map((c) => Math.round(c * 1e6))).toEqual(three.toArray().map((c) => Math.round(c * 1e6)));
      expect(ours.blendColor.getHex()).toBe(three.getHex());
    });
  }
  it('names are case-insensitive, as three reads them; function names too (CSS)', () => {
    expect(new PhongModelMaterial({ diffuse: 'SkyBlue' }).diffuse.getHex()).toBe(new Color('skyblue').getHex());
    expect(new PhongModelMaterial({ diffuse: 'RGB(1,2,3)' }).diffuse.getHex()).toBe(new Color('rgb(1,2,3)').getHex());
  });
});

describe('a texture option must be a THREE.Texture', () => {
  const FAKES: [string, unknown][] = [
    ['{ isTexture: true }', { isTexture: true }],
    ['a look-alike with a uuid and an image', { isTexture: true, uuid: 'x', image: {}, matrix: {}, source: {} }],
    ['a texture-like of another copy of three', Object.assign(Object.create({ constructor: function Texture() {} }), { isTexture: true })],
  ];
  for (const [what, fake] of FAKES) {
    it(`${what} is refused by name, in options, properties and three's maps`, () => {
      const says = /a THREE.Texture of the three that shading-lab imports, or null \(this object says isTexture but is not one/;
      expect(optionError(() => new PhongModelMaterial({ map: fake as never }), 'map').message).toMatch(says);
      expect(optionError(() => new TextureMaterial({ map: fake as never }), 'map').message).toMatch(says);
      expect(optionError(() => new TextureMaterial({ displacementMap: fake as never }), 'displacementMap').message).toMatch(says);
      const m = new TextureMaterial();
      optionError(() => (m.map = fake as never), 'map');
      expect(m.map).toBeNull();
      optionError(() => new PhongModelMaterial({ normalMap: fake as never }), 'normalMap');
    });
  }
  it('a real texture and its subclasses are taken', () => {
    const data = new DataTexture(new Uint8Array(4), 1, 1);
    expect(new PhongModelMaterial({ map: data, normalMap: data }).map).toBe(data);
    expect(new TextureMaterial({ map: new Texture() }).map).toBeInstanceOf(Texture);
  });
});

describe('URL text: own keys only, and no TypeError from a list item', () => {
  it('prototype names in a query are no options (skipped like any unknown key), never read as one', () => {
    const q = new URLSearchParams('constructor=1&__proto__=2&toString=3&hasOwnProperty=4&valueOf=5&shininess=8');
    const { values, errors } = readQuery('Lab', PHONG_MODEL_SCHEMA, q);
    expect(Object.keys(values)).toEqual(['shininess']);
    expect(errors).toEqual([]);
    expect(Object.getPrototypeOf(values)).toBe(Object.prototype);
  });
  it('a fixed light in JSON text with prototype keys or object values is an error naming the key', () => {
    const cases: [string, string][] = [
      ['[{"__proto__": {"type": "point"}}]', 'fixedLights[0].__proto__'],
      ['[{"constructor": 1}]', 'fixedLights[0].constructor'],
      ['[{"direction": {"toString": 1}}]', 'fixedLights[0].direction'],
      ['[{"intensity": {"valueOf": 1}}]', 'fixedLights[0].intensity'],
    ];
    for (const [text, option] of cases) {
      const { errors } = readQuery('Lab', PHONG_MODEL_SCHEMA, new URLSearchParams({ fixedLights: text }));
      expect(errors.map((e) => e.option)).toEqual([option]);
    }
    // the array form of a vector still reads
    const { values } = readQuery('Lab', PHONG_MODEL_SCHEMA, new URLSearchParams({ fixedLights: '[{"direction": [0, 1, 0]}]' }));
    expect((values.fixedLights as { direction: { y: number } }[])[0].direction.y).toBe(1);
  });
});

// Round trips of our materials, as three's own materials make them: clone(), copy(), and JSON
// through MaterialLoader (material.toJSON()) and ObjectLoader (mesh.toJSON()). Each copy is
// drawn in the same scene as the original: the pictures must be identical.
import { AmbientLight, DirectionalLight, DoubleSide, MaterialLoader, Mesh, ObjectLoader, PlaneGeometry, PointLight, Scene, SphereGeometry, type Material, type Texture } from 'three';
import { PatternMaterial, type PatternOptions } from '../../../../src/materials/PatternMaterial';
import { PhongModelMaterial, type PhongModelOptions } from '../../../../src/materials/PhongModelMaterial';
import { TextureMaterial, type TextureMaterialOptions } from '../../../../src/materials/TextureMaterial';
import { renderer, renderPixels, type EncodedPixels } from '../../../../tools/page/gl';
import { kit } from './citizenshipKit';

const SIZE = 256;

type Subject = 'phongThree' | 'phongClassic' | 'texture' | 'pattern';
type MaterialClass = new () => Material;

/** The subject's class and a material of it with non-default options (base Material ones too). */
function subjectMaterial(subject: Subject): { cls: MaterialClass; material: Material; map: Texture | null } {
  const map = kit.textures.color();
  const base = { side: DoubleSide, transparent: true, opacity: 0.85 };
  switch (subject) {
    case 'phongThree':
      return {
        cls: PhongModelMaterial as unknown as MaterialClass,
        map,
        material: new PhongModelMaterial({ brdf: 'three', color: 0xd08850, specular: 0x8899aa, shininess: 55, emissive: 0x101020, map, ...base } as unknown as PhongModelOptions) as unknown as Material,
      };
    case 'phongClassic':
      return {
        cls: PhongModelMaterial as unknown as MaterialClass,
        map,
        material: new PhongModelMaterial({
          diffuse: 0xc8743a,
          ambient: 0x3355aa,
          specular: 0xffffff,
          shininess: 40,
          specularModel: 'phong',
          space: 'world',
          fixedLights: [{ type: 'point', frame: 'world', position: [1, 1, 2], color: '#ffddaa', intensity: 0.6 }],
          map,
          ...base,
        } as unknown as PhongModelOptions) as unknown as Material,
      };
    case 'texture': {
      const m = new TextureMaterial({ map, lit: true, brdf: 'three', ambient: 0x335577, specular: 0x444444, shininess: 20, magFilter: 'nearest', wrap: 'mirror', bias: 0.5 } as unknown as TextureMaterialOptions) as unknown as Material;
      Object.assign(m, base);
      return { cls: TextureMaterial as unknown as MaterialClass, material: m, map };
    }
    case 'pattern': {
      const m = new PatternMaterial({ pattern: 'dots', antialias: 'box', frequency: 6, width: 0.6, color1: 0xe8b040, color2: 0x2a4a80, lit: true, ambient: 0x224466, shininess: 60 } as unknown as PatternOptions) as unknown as Material;
      Object.assign(m, base);
      return { cls: PatternMaterial as unknown as MaterialClass, material: m, map: null };
    }
  }
}

export interface RoundTripResult {
  original: EncodedPixels;
  originalAgain: EncodedPixels;
  clone: EncodedPixels;
  copy: EncodedPixels;
  materialLoader: EncodedPixels;
  objectLoader: EncodedPixels;
  /** The material types each copy came back as (the original's first). */
  types: Record<string, string>;
  /** Whether MaterialLoader knew the type before this test registered it. */
  knownBeforeRegistering: boolean;
}

/** Draws the original and each of its four copies on the same sphere, in the same scene. */
export async function citizenshipRoundTrip(args: { subject: Subject }): Promise<RoundTripResult> {
  const r = renderer(SIZE, SIZE);
  kit.resetRenderer(r);
  const { cls, material, map } = subjectMaterial(args.subject);
  const scene = new Scene();
  scene.add(new AmbientLight(0x404040, 1));
  const key = new DirectionalLight(0xffffff, 1.1);
  key.position.set(2, 3, 4);
  scene.add(key, key.target);
  const point = new PointLight(0xffbb88, 5, 0, 2);
  point.position.set(-2, 1, 2.5);
  scene.add(point);
  const back = new Mesh(new PlaneGeometry(6, 6), new (PhongModelMaterial as unknown as MaterialClass)());
  back.position.z = -1.5;
  scene.add(back);
  const mesh = new Mesh(new SphereGeometry(1, 64, 32), material);
  mesh.rotation.set(0.3, -0.5, 0.1);
  scene.add(mesh);
  const camera = kit.perspective([0, 0.4, 3.4], [0, 0, 0]);
  const draw = (object: Mesh) => {
    scene.remove(mesh);
    scene.add(object);
    scene.updateMatrixWorld(true);
    const pixels = renderPixels(r, scene, camera);
    scene.remove(object);
    scene.add(mesh);
    return pixels;
  };
  // A mesh like the original (same geometry and transform) with another material.
  const twin = (m: Material) => {
    const t = new Mesh(mesh.geometry, m);
    t.position.copy(mesh.position);
    t.quaternion.copy(mesh.quaternion);
    t.scale.copy(mesh.scale);
    return t;
  };
  const types: Record<string, string> = { original: material.type };
  const original = draw(mesh);

  const cloned = material.clone();
  types.clone = cloned.type;
  const clone = draw(twin(cloned));

  const copied = new cls().copy(material);
  types.copy = copied.type;
  const copy = draw(twin(copied));

  // Custom materials are made by MaterialLoader from their registered type.
  const knownBeforeRegistering = MaterialLoader.createMaterialFromType(material.type) instanceof cls;
  MaterialLoader.registerMaterial(material.type, cls);
  const textures: Record<string, Texture> = map ? { [map.uuid]: map } : {};
  const parsed = new MaterialLoader().setTextures(textures).parse(JSON.parse(JSON.stringify(material.toJSON())));
  types.materialLoader = parsed.type;
  const materialLoader = draw(twin(parsed));

  const loaded = (await new ObjectLoader().parseAsync(JSON.parse(JSON.stringify(mesh.toJSON())))) as Mesh;
  types.objectLoader = (loaded.material as Material).type;
  // The transform goes through a matrix decomposition in ObjectLoader; it is not under test.
  loaded.position.copy(mesh.position);
  loaded.quaternion.copy(mesh.quaternion);
  loaded.scale.copy(mesh.scale);
  const objectLoader = draw(loaded);

  // The original once more, last: the same material drawn again draws the same picture.
  const originalAgain = draw(mesh);

  kit.disposeScene(scene);
  loaded.geometry.dispose();
  return { original, originalAgain, clone, copy, materialLoader, objectLoader, types, knownBeforeRegistering };
}

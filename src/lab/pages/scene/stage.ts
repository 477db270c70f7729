import {
  AmbientLight,
  CircleGeometry,
  Color,
  DirectionalLight,
  Fog,
  HemisphereLight,
  Mesh,
  MeshPhongMaterial,
  PCFShadowMap,
  PointLight,
  Scene,
  SpotLight,
  type WebGLRenderer,
} from 'three';

export const BACKGROUND = new Color(0x0c0f14);

/** Shadow-casting light setup shared by the scene's own lights and the added ones. */
export function castShadows(light: DirectionalLight | SpotLight, size = 1024): void {
  light.castShadow = true;
  light.shadow.mapSize.set(size, size);
  // Offsets of about a shadow-map texel (12 m across / size): no acne on the double-sided models.
  light.shadow.bias = -0.0005;
  light.shadow.normalBias = 0.035 * (1024 / size);
  if (light instanceof DirectionalLight) {
    const c = light.shadow.camera;
    c.left = c.bottom = -6;
    c.right = c.top = 6;
    c.near = 0.5;
    c.far = 30;
  } else {
    light.shadow.camera.near = 0.5;
    light.shadow.camera.far = 30;
  }
}

/** The five light kinds of three.js, one of each: ambient, hemisphere, directional, point, spot. */
function baseLights(scene: Scene): void {
  const ambient = new AmbientLight(0xffffff, 0.25);
  const hemisphere = new HemisphereLight(0xb8d4ff, 0x4a3526, 0.9);
  const key = new DirectionalLight(0xfff1de, 2.4);
  key.position.set(4, 7, 5);
  castShadows(key);
  const point = new PointLight(0xff9a4d, 6, 0, 2);
  point.position.set(-3.2, 1.6, 2.4);
  const spot = new SpotLight(0x6ea6ff, 55, 0, Math.PI / 7, 0.35, 2);
  spot.position.set(2.5, 5.5, 3);
  spot.target.position.set(0.4, 0.4, 0);
  castShadows(spot);
  for (const l of [ambient, hemisphere, key, point, spot]) l.name = `scene ${l.type}`;
  scene.add(ambient, hemisphere, key, key.target, point, spot, spot.target);
}

/** The world the models stand in: background, fog, a round ground that takes shadows, and the five lights. */
export function createStage(renderer: WebGLRenderer): { scene: Scene; ground: Mesh } {
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = PCFShadowMap;
  const scene = new Scene();
  scene.background = BACKGROUND;
  scene.fog = new Fog(BACKGROUND, 8, 21);
  const ground = new Mesh(new CircleGeometry(24, 96), new MeshPhongMaterial({ color: 0x9a968e, specular: 0x1a1a1a, shininess: 12 }));
  ground.name = 'ground';
  ground.rotation.x = -Math.PI / 2;
  ground.receiveShadow = true;
  scene.add(ground);
  baseLights(scene);
  return { scene, ground };
}

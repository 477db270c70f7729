// The CPU side of the lighting tests: what each pixel should be, evaluated in world space
// with analytic geometry. It shares no code with the library it judges: the lights are read
// from three's light objects and shaded by this folder's own model (lightModel.ts), the
// output encoded by three's transfer functions written out (output.ts).
import { Vector3, Vector4, type OrthographicCamera } from 'three';
import { makeCamera, makeGeometry, makeLight, TEXTURE_SIZE, textureData, type LightingSceneSpec } from '../../../tools/page/lightingScene';
import { fixedLightAsThree, modelLights, modelSurface, shadeModel, type ModelLights } from './lightModel';
import { decodeSrgb, srgb8 as toSRGB8 } from '../../shared/srgb';
import { add, dot, mul, normalize, scale, sub, type Vec3 } from './vec';

const v3 = (v: Vector3): Vec3 => [v.x, v.y, v.z];

export interface Reference {
  size: number;
  /** sRGB 8-bit RGB per pixel. */
  srgb8: Uint8Array;
  /** 1 where the pixel is well inside the probe (no silhouette or edge in it). */
  mask: Uint8Array;
}

/** The spec's lights and the material's fixed lights, as three's light objects, in the model. */
function sceneModelLights(spec: LightingSceneSpec): ModelLights {
  const camera = makeCamera(spec);
  const fixed = (spec.material.fixedLights ?? []) as Record<string, unknown>[];
  return modelLights([...spec.lights.map(makeLight), ...fixed.map((f) => fixedLightAsThree(f, camera))]);
}

/** Bilinear sample of the test texture (sRGB decoded per texel, as the hardware does), u repeating, v clamped. */
let texels: Uint8Array | null = null;
function sampleTexture(u: number, v: number): Vec3 {
  const { width, height } = TEXTURE_SIZE;
  const data = (texels ??= textureData());
  const x = u * width - 0.5;
  const y = Math.min(Math.max(v * height - 0.5, 0), height - 1);
  const x0 = Math.floor(x);
  const y0 = Math.floor(y);
  const fx = x - x0;
  const fy = y - y0;
  const texel = (i: number, j: number): Vec3 => {
    const ii = ((i % width) + width) % width;
    const jj = Math.min(Math.max(j, 0), height - 1);
    const k = (jj * width + ii) * 4;
    return [decodeSrgb(data[k] / 255), decodeSrgb(data[k + 1] / 255), decodeSrgb(data[k + 2] / 255)];
  };
  const row = (j: number) => add(scale(texel(x0, j), 1 - fx), scale(texel(x0 + 1, j), fx));
  return add(scale(row(y0), 1 - fy), scale(row(y0 + 1), fy));
}

/** SphereGeometry's uv at a point of the unit sphere. */
function sphereUv(p: Vec3): [number, number] {
  const theta = Math.acos(Math.min(Math.max(p[1], -1), 1));
  let phi = Math.atan2(p[2], -p[0]);
  if (phi < 0) phi += 2 * Math.PI;
  return [phi / (2 * Math.PI), 1 - theta / Math.PI];
}

function pixelRay(spec: LightingSceneSpec, camera: ReturnType<typeof makeCamera>, px: number, py: number): { origin: Vec3; dir: Vec3 } {
  const ndc = (z: number) => v3(new Vector3(((px + 0.5) / spec.size) * 2 - 1, 1 - ((py + 0.5) / spec.size) * 2, z).unproject(camera));
  // Through the pixel centre from the near plane to the middle of the frustum: right for both kinds of camera.
  const near = ndc(-1);
  return { origin: near, dir: normalize(sub(ndc(0.5), near)) };
}

/** The unit vector towards the eye at p: to the camera, or for an orthographic one its back axis everywhere. */
function eyeAt(camera: ReturnType<typeof makeCamera>, p: Vec3): Vec3 {
  if ((camera as OrthographicCamera).isOrthographicCamera) return normalize(v3(new Vector3(0, 0, 1).transformDirection(camera.matrixWorld)));
  return normalize(sub(v3(camera.position), p));
}

/** Per-fragment reference: the model at each pixel centre on the analytic surface. */
export function fragmentReference(spec: LightingSceneSpec): Reference {
  const surface = modelSurface(spec.material);
  const lights = sceneModelLights(spec);
  return surfaceReference(spec, (p, n, e) => {
    let tint: Vec3 = [1, 1, 1];
    if (spec.vertexColors) tint = mul(tint, add([0.5, 0.5, 0.5], scale(p, 0.5)));
    if (spec.texture && spec.geometry.kind === 'sphere') tint = mul(tint, sampleTexture(...sphereUv(p)));
    return shadeModel(surface, lights, p, n, e, tint);
  });
}

/**
 * The analytic surface's pixels shaded by `shade(p, n, e)` (world space; linear RGB out):
 * for a test that states its own formula.
 */
export function surfaceReference(spec: LightingSceneSpec, shade: (p: Vec3, n: Vec3, e: Vec3) => Vec3): Reference {
  const size = spec.size;
  const srgb8 = new Uint8Array(size * size * 3);
  const mask = new Uint8Array(size * size);
  const camera = makeCamera(spec);
  for (let py = 0; py < size; py++) {
    for (let px = 0; px < size; px++) {
      const hit = surfaceAt(spec, pixelRay(spec, camera, px, py));
      if (!hit) continue;
      const k = py * size + px;
      srgb8.set(toSRGB8(shade(hit.p, hit.n, eyeAt(camera, hit.p))), k * 3);
      mask[k] = 1;
    }
  }
  return { size, srgb8, mask };
}

// Where a pixel's ray meets the unit sphere or the unit plane, away from the silhouette.
function surfaceAt(spec: LightingSceneSpec, { origin, dir }: { origin: Vec3; dir: Vec3 }): { p: Vec3; n: Vec3 } | null {
  if (spec.geometry.kind === 'sphere') {
    const b = dot(origin, dir);
    const disc = b * b - (dot(origin, origin) - 1);
    // Closest approach of the ray to the centre, as a fraction of the radius.
    const closest = Math.sqrt(Math.max(0, dot(origin, origin) - b * b));
    if (disc <= 0 || closest >= 0.96) return null;
    const p = add(origin, scale(dir, -b - Math.sqrt(disc)));
    return { p, n: p };
  }
  if (Math.abs(dir[2]) < 1e-9) return null;
  const t = -origin[2] / dir[2];
  const p = add(origin, scale(dir, t));
  return t > 0 && Math.abs(p[0]) < 0.96 && Math.abs(p[1]) < 0.96 ? { p, n: [0, 0, 1] } : null;
}

/**
 * Per-vertex (Gouraud) reference: the model at the mesh's vertices, then the colour
 * interpolated perspective-correctly across each triangle with a depth test, as the GPU does.
 */
export function vertexReference(spec: LightingSceneSpec): Reference {
  const surface = modelSurface(spec.material);
  const lights = sceneModelLights(spec);
  const camera = makeCamera(spec);
  const g = makeGeometry(spec);
  const pos = g.getAttribute('position');
  const nor = g.getAttribute('normal');
  const col = g.getAttribute('color');
  const size = spec.size;
  const vp = camera.projectionMatrix.clone().multiply(camera.matrixWorldInverse);
  const vertex = Array.from({ length: pos.count }, (_, i) => {
    const p: Vec3 = [pos.getX(i), pos.getY(i), pos.getZ(i)];
    const n = normalize([nor.getX(i), nor.getY(i), nor.getZ(i)]);
    const tint: Vec3 = col ? [col.getX(i), col.getY(i), col.getZ(i)] : [1, 1, 1];
    const clip = new Vector4(p[0], p[1], p[2], 1).applyMatrix4(vp);
    return { color: shadeModel(surface, lights, p, n, eyeAt(camera, p), tint), x: ((clip.x / clip.w + 1) / 2) * size, y: ((1 - clip.y / clip.w) / 2) * size, z: clip.z / clip.w, w: clip.w };
  });
  const depth = new Float64Array(size * size).fill(Infinity);
  const linear = new Float64Array(size * size * 3);
  const covered = new Uint8Array(size * size);
  const index = g.getIndex()!;
  for (let t = 0; t < index.count; t += 3) {
    const [a, b, c] = [vertex[index.getX(t)], vertex[index.getX(t + 1)], vertex[index.getX(t + 2)]];
    const area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (Math.abs(area) < 1e-12) continue;
    const x0 = Math.max(0, Math.floor(Math.min(a.x, b.x, c.x)));
    const x1 = Math.min(size - 1, Math.ceil(Math.max(a.x, b.x, c.x)));
    const y0 = Math.max(0, Math.floor(Math.min(a.y, b.y, c.y)));
    const y1 = Math.min(size - 1, Math.ceil(Math.max(a.y, b.y, c.y)));
    for (let py = y0; py <= y1; py++) {
      for (let px = x0; px <= x1; px++) {
        const sx = px + 0.5;
        const sy = py + 0.5;
        const l0 = ((b.x - sx) * (c.y - sy) - (c.x - sx) * (b.y - sy)) / area;
        const l1 = ((c.x - sx) * (a.y - sy) - (a.x - sx) * (c.y - sy)) / area;
        const l2 = 1 - l0 - l1;
        if (l0 < -1e-9 || l1 < -1e-9 || l2 < -1e-9) continue;
        const z = l0 * a.z + l1 * b.z + l2 * c.z;
        const k = py * size + px;
        if (z >= depth[k]) continue;
        depth[k] = z;
        const q = [l0 / a.w, l1 / b.w, l2 / c.w];
        const sum = q[0] + q[1] + q[2];
        for (let ch = 0; ch < 3; ch++) linear[k * 3 + ch] = (q[0] * a.color[ch] + q[1] * b.color[ch] + q[2] * c.color[ch]) / sum;
        covered[k] = 1;
      }
    }
  }
  const srgb8 = new Uint8Array(size * size * 3);
  const mask = new Uint8Array(size * size);
  for (let py = 1; py < size - 1; py++) {
    for (let px = 1; px < size - 1; px++) {
      const k = py * size + px;
      // Interior: the pixel and its neighbours are all covered (no silhouette through it).
      if (!(covered[k] && covered[k - 1] && covered[k + 1] && covered[k - size] && covered[k + size])) continue;
      srgb8.set(toSRGB8([linear[k * 3], linear[k * 3 + 1], linear[k * 3 + 2]]), k * 3);
      mask[k] = 1;
    }
  }
  return { size, srgb8, mask };
}

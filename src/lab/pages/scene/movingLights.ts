import { Color, Group, InstancedMesh, Matrix4, MeshBasicMaterial, PointLight, SphereGeometry } from 'three';

/** How far each moving light reaches (PointLight.distance): short, so a pixel sees only a few of them. */
export const MOVING_RANGE = 1.1;
const INTENSITY = 0.9;
const GOLDEN = 0.6180339887;
const frac = (x: number) => x - Math.floor(x);

/** The path of the i-th light: a circle about the models at its own radius, height and speed. */
function pathOf(i: number) {
  return {
    a0: frac(i * GOLDEN) * Math.PI * 2,
    // sqrt: even over the disc's area, not crowded at its centre
    r: 0.5 + 5 * Math.sqrt(frac(i * 0.7548776662 + 0.13)),
    w: (0.12 + 0.3 * frac(i * 0.5698402910)) * (i % 2 ? 1 : -1),
    y: 0.15 + 1.0 * frac(i * 0.8191725134 + 0.41),
  };
}

/**
 * Hundreds of coloured point lights of finite range moving over the models, each with a small
 * unlit marker (one InstancedMesh, so the markers cost one draw whatever the count). Positions are
 * a function of time only, so a paused set (time 0) is the same picture on every mount.
 */
export class MovingLights extends Group {
  private readonly lights: PointLight[] = [];
  private readonly markerGeometry = new SphereGeometry(0.035, 8, 6);
  private readonly markerMaterial = new MeshBasicMaterial();
  private markers: InstancedMesh | null = null;

  constructor() {
    super();
    this.name = 'moving lights';
  }

  /** Adds or removes lights until there are `n` (the markers are remade for the new count). */
  set(n: number): void {
    if (n === this.lights.length) return;
    while (this.lights.length < n) {
      const i = this.lights.length;
      const l = new PointLight(new Color().setHSL(frac(i * GOLDEN + 0.05), 0.85, 0.55), INTENSITY, MOVING_RANGE, 2);
      l.name = `moving light ${i}`;
      this.lights.push(l);
      this.add(l);
    }
    while (this.lights.length > n) {
      const l = this.lights.pop()!;
      this.remove(l);
      l.dispose();
    }
    this.remakeMarkers();
  }

  private remakeMarkers(): void {
    if (this.markers) (this.remove(this.markers), this.markers.dispose());
    this.markers = null;
    if (!this.lights.length) return;
    const m = new InstancedMesh(this.markerGeometry, this.markerMaterial, this.lights.length);
    m.name = 'moving light markers';
    m.frustumCulled = false; // the instances move; the mesh's own bounds would not follow
    this.lights.forEach((l, i) => m.setColorAt(i, l.color));
    this.markers = m;
    this.add(m);
  }

  /** Puts every light where its path is at `seconds`. */
  place(seconds: number): void {
    const matrix = new Matrix4();
    this.lights.forEach((l, i) => {
      const p = pathOf(i);
      const a = p.a0 + p.w * seconds;
      l.position.set(p.r * Math.cos(a), p.y + 0.2 * Math.sin(1.3 * seconds + i), p.r * Math.sin(a) - 0.3);
      this.markers?.setMatrixAt(i, matrix.makeTranslation(l.position));
    });
    if (this.markers) this.markers.instanceMatrix.needsUpdate = true;
  }

  override dispose(): void {
    this.set(0);
    this.markerGeometry.dispose();
    this.markerMaterial.dispose();
  }
}

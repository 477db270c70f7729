import { DirectionalLight, Group, PointLight, Vector3, type Camera } from 'three';
import type { FixedLightInput } from '../../../index';

type Frame = 'view' | 'world';
type Vec3 = [number, number, number];

/** A fixed light of the page: the lecture's lightDir (directional) or lightPos (a point light). */
export type FixedSpec = { frame: Frame; direction: Vec3; position?: undefined } | { frame: Frame; position: Vec3; direction?: undefined };

/** The lecture's `const vec3 lightPos = vec3(10,10,0)`. */
export const LIGHT_POS: Vec3 = [10, 10, 0];

/** The page's fixedLight choices (LIGHTING_PAGE_SCHEMA.fixedLight). */
export const FIXED: Record<string, FixedSpec | null> = {
  none: null,
  'z-axis camera': { frame: 'view', direction: [0, 0, 1] },
  'y-axis camera': { frame: 'view', direction: [0, 1, 0] },
  'y-axis world': { frame: 'world', direction: [0, 1, 0] },
  'lightPos view': { frame: 'view', position: LIGHT_POS },
  'lightPos world': { frame: 'world', position: LIGHT_POS },
};

const otherFrame = (f: Frame): Frame => (f === 'view' ? 'world' : 'view');

/**
 * The material's fixedLights option for a choice. A point light has no falloff (decay 0), as
 * the lecture's shader has none. `flipFrame`: the same light given in the other frame.
 */
export function fixedLightsFor(choice: string, intensity: number, flipFrame = false): FixedLightInput[] {
  const f = FIXED[choice];
  if (!f) return [];
  const frame = flipFrame ? otherFrame(f.frame) : f.frame;
  if (f.position) return [{ type: 'point', frame, position: f.position, intensity, decay: 0 }];
  return [{ type: 'directional', frame, direction: f.direction, intensity }];
}

/**
 * three's half has no material-owned lights: a directional or point light stands in, placed
 * each frame (a view-frame light moves with the camera).
 */
export class FixedStandIn extends Group {
  private readonly directional = new DirectionalLight();
  private readonly point = new PointLight(0xffffff, 1, 0, 0);
  private readonly v = new Vector3();

  constructor() {
    super();
    this.add(this.directional, this.directional.target, this.point);
    this.hide();
  }

  /** Places and shows the stand-in for `choice` at `intensity`, for this camera. */
  show(choice: string, intensity: number, camera: Camera): void {
    const f = FIXED[choice];
    if (!f) return this.hide();
    const light = f.position ? this.point : this.directional;
    this.v.fromArray(f.position ?? f.direction);
    if (f.frame === 'view') {
      if (f.position) this.v.applyMatrix4(camera.matrixWorld);
      else this.v.transformDirection(camera.matrixWorld);
    }
    light.position.copy(this.v);
    light.intensity = intensity;
    light.visible = true;
  }

  hide(): void {
    this.directional.visible = this.point.visible = false;
  }
}

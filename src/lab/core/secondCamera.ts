import { Spherical, Vector3, type PerspectiveCamera } from 'three';

const EDGE = 0.01; // radians kept from the poles, where lookAt has no up

/**
 * The two-cameras layout's other viewpoint: `first` turned about `target` by `azimuth` degrees
 * (around the up axis) and raised by `elevation` degrees, looking at the target, with the first
 * camera's lens. Written into `out`.
 */
export function turnedCamera(first: PerspectiveCamera, target: Vector3, azimuth: number, elevation: number, out: PerspectiveCamera): PerspectiveCamera {
  out.copy(first, false);
  const offset = new Vector3().subVectors(first.position, target);
  const s = new Spherical().setFromVector3(offset);
  s.theta += (azimuth * Math.PI) / 180;
  s.phi = Math.min(Math.PI - EDGE, Math.max(EDGE, s.phi - (elevation * Math.PI) / 180));
  out.position.copy(target).add(offset.setFromSpherical(s));
  out.lookAt(target);
  out.updateMatrixWorld(true);
  return out;
}

/** What a label says of a turned viewpoint (degrees, signed as the layout's options). */
export function describeTurn(azimuth: number, elevation: number): string {
  const signed = (v: number) => `${v > 0 ? '+' : v < 0 ? '−' : ''}${Math.abs(v)}°`;
  const parts = [azimuth ? `azimuth ${signed(azimuth)}` : '', elevation ? `elevation ${signed(elevation)}` : ''].filter(Boolean);
  return parts.length ? `second camera, ${parts.join(', ')}` : 'second camera';
}

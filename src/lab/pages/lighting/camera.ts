import { Vector3 } from 'three';
import type { ParamValue } from '../../../index';
import type { LabOrbitControls } from '../../core/orbitCamera';
import type { DemoLayout, Preset } from '../../core/page';

/** The camera's distance from the probe's centre. */
export const CAMERA_DISTANCE = 4.2;

const RAD = Math.PI / 180;
const ORIGIN = new Vector3();

/** Where the page's azimuth and elevation put the camera (on a sphere of CAMERA_DISTANCE about the probe). */
export function cameraPosition(azimuth: number, elevation: number): [number, number, number] {
  const a = azimuth * RAD;
  const e = elevation * RAD;
  return [Math.sin(a) * Math.cos(e) * CAMERA_DISTANCE, Math.sin(e) * CAMERA_DISTANCE, Math.cos(a) * Math.cos(e) * CAMERA_DISTANCE];
}

/**
 * Makes the page's view settings the camera's home (where Reset view goes), when they (or the
 * probe) change: between changes the student's orbit is kept.
 */
export function createCameraPlacer(orbit: LabOrbitControls) {
  let key = '';
  return (page: Record<string, ParamValue>, twoSided: boolean) => {
    const az = page.azimuth as number;
    const el = page.elevation as number;
    const next = `${page.probe}/${page.segments}/${az}/${el}`;
    if (next === key) return;
    key = next;
    // A plane with twoSided on and no view asked for: look at its back.
    const back = page.probe === 'plane' && twoSided && az === 0 && el === 0;
    orbit.setHome(back ? { x: 0.6, y: 0.4, z: -4.2 } : new Vector3(...cameraPosition(az, el)), ORIGIN);
  };
}

/**
 * How the two sides are shown: the page's `layout` choice, or else the demo's, or else side by
 * side on the sphere probe (both spheres whole: a highlight right of centre is not cut off)
 * and split on the plane and knot, whose halves line up.
 */
export function layoutOf(page: Record<string, ParamValue>, demo?: Preset): DemoLayout {
  if (page.layout !== 'auto') return page.layout as DemoLayout;
  return demo?.layout ?? (page.probe === 'sphere' ? 'side-by-side' : 'split');
}

/** two-cameras: the second viewpoint a quarter turn round, level when the first looks down (and from 40° above when it is level). */
export const SECOND_VIEWPOINT = (page: Record<string, ParamValue>) => ({ azimuth: 90, elevation: (page.elevation as number) === 0 ? 40 : -(page.elevation as number) });

// Which of three's lights PackedLighting takes as data (no node material rebuilds when they come,
// go or change), and which it leaves to three's own per-light nodes: a light with a shadow (its
// shadow map is a node of its own), a spot light with a map, a colour node or IES profile, a rect
// area light, a light probe, a light node, and any subclass three's nodes may treat differently.
import { AmbientLight, DirectionalLight, HemisphereLight, PointLight, SpotLight, type Light } from 'three';

const PACKED_CLASSES: Function[] = [AmbientLight, HemisphereLight, DirectionalLight, PointLight, SpotLight];

export function isPackable(light: Light): boolean {
  if ((light as unknown as { isNode?: boolean }).isNode === true || light.castShadow) return false;
  if (!PACKED_CLASSES.includes(light.constructor)) return false;
  const spot = light as SpotLight & { colorNode?: unknown };
  return !spot.isSpotLight || (spot.map === null && spot.colorNode === undefined);
}

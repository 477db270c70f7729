import { smoothstep } from '../vec3';

/** Twin of src/glsl/lighting/spotAttenuation.glsl */
export const spotAttenuation = (coneCos: number, penumbraCos: number, angleCos: number): number =>
  smoothstep(coneCos, penumbraCos, angleCos);

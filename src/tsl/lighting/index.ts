// The lighting terms of the GLSL library (src/glsl/lighting) as TSL: the same names, the same
// meaning, the same TypeScript twins (src/reference/lighting).
export { slLambert } from './lambert';
export { slPhongSpecular } from './phongSpecular';
export { slBlinnSpecular } from './blinnSpecular';
export { slSpecularTerm, type SpecularModel } from './specularTerm';
export { slCutoffWindow } from './cutoffWindow';
export { slDistanceAttenuation } from './distanceAttenuation';
export { slSpotAttenuation } from './spotAttenuation';
export { slHemisphereAmbient } from './hemisphereAmbient';
export { slProbeIrradiance } from './probeIrradiance';
export { slEyeVectorView, slEyeVectorWorld } from './eyeVector';
export { slDiffuseBrdf, slSpecularBrdf, type Brdf } from './brdf';
export { slPhongLight, type SlLightSums, type SlPhongOptions } from './phongLight';
export { slPhongPackedLight, slPackedLightIncidence } from './phongPackedLight';
export { slPhongShapedLight, slShapedLightIncidence } from './phongShapedLight';
export { slSRGBTransferOETF } from './sRGBTransferOETF';
export { slPhongLightSlot, slLightSlotIncidence, type SlShadowOf } from './phongLightSlot';
export { slPhongSceneLights, type SlSceneLights } from './phongSceneLights';
export { slClusterIndex } from './clusterIndex';

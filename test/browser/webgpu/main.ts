// The WebGPURenderer harness page: window.sl.scenes[name] for every scene module, one import per file.
import { registerScenes } from '../../../tools/page/registerScenes';
import * as convertNode from './scenes/convertNode';
import * as glslUnderWebGPU from './scenes/glslUnderWebGPU';
import * as packedLighting from './scenes/packedLighting';
import * as phongNode from './scenes/phongNode';
import * as shadowFog from './scenes/shadowFog';
import * as tslExample from './scenes/tslExample';
import * as manyPackedLights from './scenes/manyPackedLights';
import * as tslLighting from './scenes/tslLighting';

registerScenes({ convertNode, glslUnderWebGPU, manyPackedLights, packedLighting, phongNode, shadowFog, tslExample, tslLighting });

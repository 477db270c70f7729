// The WebGPURenderer harness page: window.sl.scenes[name] for every scene module, one import per file.
import { registerScenes } from '../../../tools/page/registerScenes';
import * as phongNode from './scenes/phongNode';
import * as tslLighting from './scenes/tslLighting';

registerScenes({ phongNode, tslLighting });

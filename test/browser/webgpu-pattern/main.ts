import { registerScenes } from '../../../tools/page/registerScenes';

registerScenes(import.meta.glob('./scenes/*.ts', { eager: true }));

import { registerScenes } from '../../test/browser/page/registerScenes';

registerScenes(import.meta.glob('./scenes/*.ts', { eager: true }));

import { registerScenes } from './registerScenes';

registerScenes(import.meta.glob('./scenes/*.ts', { eager: true }));

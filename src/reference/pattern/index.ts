export * from './stripes';
export * from './checker';
export * from './grid';
export * from './dots';
export * from './rings';
export * from './radialDirection';
export * from './coverage';

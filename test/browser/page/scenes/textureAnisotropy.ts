// The texture benchmark's minification error, reused by a test: anisotropic filtering is
// checked by what it is for (less error at a grazing angle), not only timed.
export { textureMaxAnisotropy, textureMinificationErrors } from '../../../../tools/page/textureMinification';

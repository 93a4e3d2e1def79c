// The loaders, in one import: models (JSON with flat attribute arrays, or glTF 2.0) and textures
// (PNG/JPEG/WebP/GIF images) from URLs, validated at the boundary: every problem in the data
// becomes an Error that names the URL, the field and the first bad index.
export { ModelError } from './ModelError.js';
export { TextureError } from './TextureError.js';
export { MODEL_ATTRIBUTES, parseModel } from './parseModel.js';
export { DEFAULT_MAX_MODEL_BYTES, loadModel } from './loadModel.js';
export { loadTexture } from './loadTexture.js';
export { GLTFLoader } from './GLTFLoader.js';
export { parseGLTF } from './parseGLTF.js';

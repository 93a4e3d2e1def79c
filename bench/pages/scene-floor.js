// The floor: the raw loop of ./scene-raw.js plus, per airplane, the math a scene graph must do
// (Euler to quaternion, TRS, modelView, normal matrix, frustum test, depth, copies).
import { rawScene } from './scene-raw.js';

export const setup = (options) => rawScene(options, true);

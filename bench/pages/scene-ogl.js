// OGL 1.0.11: the meshes scene of ./meshes.js on OGL, the same code as gyrogl's.
import * as ogl from '/node_modules/ogl/src/index.js';
import { meshScene } from './meshes.js';

export const setup = meshScene(ogl);

// gyrogl: the meshes scene of ./meshes.js on gyrogl.
import * as gyrogl from '/src/index.js';
import { meshScene } from './meshes.js';

export const setup = meshScene(gyrogl);

// What a TypeScript project sees of gyrogl: `npm run test:types` type-checks this file under
// --strict against the generated types (types/, resolved through package.json's exports as
// 'gyrogl' and 'gyrogl/math'). Each @ts-expect-error marks code that must NOT type-check:
// if it ever does, tsc fails with "Unused '@ts-expect-error' directive".
import {
  Renderer,
  Camera,
  Transform,
  Mesh,
  Program,
  Geometry,
  Texture,
  RenderTarget,
  Raycast,
  Box,
  Quat,
  Vec3,
} from 'gyrogl';
import type { GLContext, MeshOptions, ProgramOptions, RendererOptions } from 'gyrogl';
import { Quat as MathQuat, Euler, quatFromEuler } from 'gyrogl/math';

// The option types are exported, and Partial<> of each works (no generic parameter to give).
const rendererOptions: RendererOptions = { width: 320, height: 240, dpr: 2, webgl: 1 };
const renderer = new Renderer(rendererOptions);
const gl: GLContext = renderer.gl;
const programOptions: ProgramOptions = { vertex: 'void main() {}', fragment: 'void main() {}' };
const partialProgram: Partial<ProgramOptions> = { transparent: true };
const program = new Program(gl, { ...programOptions, ...partialProgram });
const partialMesh: Partial<MeshOptions> = { renderOrder: 1 };
const geometry: Geometry = new Box(gl);
const meshOptions: MeshOptions = { geometry, program, ...partialMesh };
const mesh = new Mesh(gl, meshOptions);
const scene = new Transform();
mesh.setParent(scene);
const camera = new Camera(gl, { fov: 35 });
camera.position.set(0, 0, 5);

// RenderTarget is exported: render into it, then use its texture.
const target = new RenderTarget(gl, { width: 64, height: 64 });
renderer.render({ scene, camera, target });
const texture: Texture = target.texture;

// Picking: the meshes under the mouse, nearest first, with the hit on each.
const raycast = new Raycast().castMouse(camera, [0.1, -0.2]);
const picked = raycast.intersectMeshes([mesh], { cullFace: false });
const hitPoint: Vec3 | undefined = picked[0]?.hit?.point;
// @ts-expect-error: the mouse is [x, y], not a number
raycast.castMouse(camera, 0.5);

// The math types are the same from both entries.
const q: MathQuat = new Quat().fromEuler(new Euler(0, 1, 0));
const v = new Vec3(1, 0, 0).applyQuaternion(q);
const angles: number[] = quatFromEuler([0, 0, 0, 0], [0.1, 0.2, 0.3], 'YXZ');

// @ts-expect-error: webgl is 1 or 2
export const badWebgl: RendererOptions = { webgl: 3 };
// @ts-expect-error: a canvas, not a selector string
export const badCanvas: RendererOptions = { canvas: '#canvas' };
// @ts-expect-error: a Mesh needs its geometry and program
export const noProgram: MeshOptions = { geometry };
// @ts-expect-error: a Program needs both shaders
export const noFragment: ProgramOptions = { vertex: 'void main() {}' };
// @ts-expect-error: sizes are numbers
export const badTarget = new RenderTarget(gl, { width: '64' });
// @ts-expect-error: the context comes first
export const badMesh = new Mesh({ geometry, program });
// @ts-expect-error: a string is not a Quat
export const notQuat: MathQuat = 'not a quaternion';

export const used = [mesh, texture, v, angles, hitPoint];

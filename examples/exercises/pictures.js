// What Run draws for each exercise: the calls made from the picture's inputs (the sliders
// of the page, degrees on the sliders, radians in the calls where the statement says so),
// and the pose (a 3×3 matrix, three rows) that the returned values give the airplane or the
// top. The reference's values give the ghost's pose the same way. DOM-free.
import * as M from './math.js';

const { DEG } = M;
const UNIT_X = [1, 0, 0];
const UNIT_Y = [0, 1, 0];
const UNIT_Z = [0, 0, 1];
const fromQuat = ([q]) => M.rowsOfQuat(q);
const euler = (s) => [s.alpha * DEG, s.beta * DEG, s.gamma * DEG];

/**
 * @typedef {object} Picture
 * @property {string[]} inputs  the parameters of the page's schema this exercise uses
 * @property {'airplane' | 'top'} model
 * @property {(state: any) => any[][]} calls  argument lists for the student's function
 * @property {(values: any[], calls: any[][]) => number[][]} pose  the model's matrix (rows)
 */

/** @type {Record<string, Picture>} */
export const PICTURES = {
  'rotation-matrices': {
    inputs: ['axis', 'angle'],
    model: 'airplane',
    calls: (s) => [[s.axis, s.angle * DEG]],
    pose: ([m]) => m,
  },
  'yxz-matrix': { inputs: ['alpha', 'beta', 'gamma'], model: 'airplane', calls: (s) => [euler(s)], pose: ([m]) => m },
  'axis-angle': {
    inputs: ['ux', 'uy', 'uz', 'degrees'],
    model: 'airplane',
    // A zero axis has no direction: the picture then turns about y (the statement excludes it).
    calls: (s) => [[s.ux === 0 && s.uy === 0 && s.uz === 0 ? [0, 1, 0] : [s.ux, s.uy, s.uz], s.degrees]],
    pose: fromQuat,
  },
  'euler-to-quat': { inputs: ['alpha', 'beta', 'gamma'], model: 'airplane', calls: (s) => [euler(s)], pose: fromQuat },
  'quat-multiply': {
    inputs: ['turnA', 'turnB'],
    model: 'airplane',
    calls: (s) => [[M.qy(s.turnA * DEG), M.qx(s.turnB * DEG)]],
    pose: fromQuat,
  },
  'rotate-vector': {
    inputs: ['alpha', 'beta', 'gamma'],
    model: 'airplane',
    // The airplane's three axes turned one by one: the columns of its matrix.
    calls: (s) => {
      const q = M.referenceQuatYXZ(...euler(s));
      return [UNIT_X, UNIT_Y, UNIT_Z].map((v) => [q, v]);
    },
    pose: ([x, y, z]) => [0, 1, 2].map((r) => [x[r], y[r], z[r]]),
  },
  'matrix-to-euler': {
    inputs: ['alpha', 'beta', 'gamma'],
    model: 'airplane',
    calls: (s) => [[M.referenceYXZ(...euler(s))]],
    pose: ([a]) => M.referenceYXZ(a[0], a[1], a[2]),
  },
  'spinning-top': { inputs: ['time'], model: 'top', calls: (s) => [[s.time]], pose: fromQuat },
  slerp: {
    inputs: ['turnA', 'turnB', 't'],
    model: 'airplane',
    calls: (s) => [[M.qy(s.turnA * DEG), M.qx(s.turnB * DEG), s.t]],
    pose: fromQuat,
  },
};

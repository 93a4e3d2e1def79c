// "Copy as code": the current orientation as a few lines of gyrogl, three.js or gl-matrix,
// written from the Euler angles in the selected convention, so that each snippet shows how
// that library spells the convention. Each snippet ends with `q`, that library's quaternion.
// Pure string building: nothing here is ever evaluated (the tests run the text against the
// real libraries).

const AXIS_NAME = { x: 'X', y: 'Y', z: 'Z' };

/** The libraries offered, in button order. */
export const LIBRARIES = Object.freeze(['gyrogl', 'three', 'gl-matrix']);

/**
 * A number as code: up to 6 decimals (1e-6 degrees is far below anything visible), no
 * trailing zeros, no "-0".
 * @param {number} v
 * @returns {string}
 */
export function num(v) {
  let s = (Math.round(v * 1e6) / 1e6).toFixed(6).replace(/\.?0+$/, '');
  if (s === '-0') s = '0';
  return s;
}

/**
 * The three elementary turns of a sequence, in the order they multiply (left to right):
 * intrinsic 'ABC' with [p, q, r] is R_A(p)·R_B(q)·R_C(r); extrinsic 'abc' is R_c(r)·R_b(q)·R_a(p).
 * @param {ArrayLike<number>} angles degrees, in letter order
 * @param {string} seq
 * @returns {Array<{ axis: string, angle: number }>} axis 'X' | 'Y' | 'Z'
 */
export function productOrder(angles, seq) {
  const axes = [...seq.toLowerCase()].map((a) => AXIS_NAME[a]);
  const turns = axes.map((axis, i) => ({ axis, angle: angles[i] }));
  return seq === seq.toUpperCase() ? turns : turns.reverse();
}

/**
 * @param {ArrayLike<number>} angles degrees, letter order of `seq`
 * @param {string} seq one of the 24 sequences
 * @returns {string}
 */
export function gyroglSnippet(angles, seq) {
  const list = Array.from(angles, (a) => `${num(a)} * deg`).join(', ');
  return [
    "import { Quat, quatFromEuler } from 'gyrogl';",
    '',
    'const deg = Math.PI / 180;',
    `// '${seq}': ${describe(seq)}; angles in the order of the letters, radians`,
    `const q = quatFromEuler(new Quat(), [${list}], '${seq}');`,
    '// mesh.quaternion.copy(q);',
  ].join('\n');
}

/**
 * three.js has Euler orders for the six Tait-Bryan sequences only, intrinsic, with the
 * angles stored by axis (x, y, z) whatever the order; extrinsic 'abc' is intrinsic 'CBA'.
 * Proper sequences are composed from three axis-angle quaternions.
 * @param {ArrayLike<number>} angles degrees
 * @param {string} seq
 * @returns {string}
 */
export function threeSnippet(angles, seq) {
  const turns = productOrder(angles, seq);
  const head = ["import * as THREE from 'three';", '', 'const deg = Math.PI / 180;'];
  const proper = seq[0].toLowerCase() === seq[2].toLowerCase();
  if (!proper) {
    const order = turns.map((t) => t.axis).join('');
    const byAxis = { X: 0, Y: 0, Z: 0 };
    for (const t of turns) byAxis[t.axis] = t.angle;
    const note =
      seq === seq.toUpperCase()
        ? `// THREE.Euler(x, y, z, '${order}'): angles by axis, applied as R${order[0]}·R${order[1]}·R${order[2]}`
        : `// extrinsic '${seq}' = intrinsic '${order}' (same angles, reversed order); THREE.Euler takes angles by axis`;
    return [
      ...head,
      note,
      `const euler = new THREE.Euler(${num(byAxis.X)} * deg, ${num(byAxis.Y)} * deg, ${num(byAxis.Z)} * deg, '${order}');`,
      'const q = new THREE.Quaternion().setFromEuler(euler);',
      '// mesh.quaternion.copy(q);  or  mesh.rotation.copy(euler);',
    ].join('\n');
  }
  const vec = { X: '1, 0, 0', Y: '0, 1, 0', Z: '0, 0, 1' };
  const factor = (t) => `new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(${vec[t.axis]}), ${num(t.angle)} * deg)`;
  return [
    ...head,
    `// three.js has no Euler order '${seq.toUpperCase()}': multiply R${turns[0].axis}·R${turns[1].axis}·R${turns[2].axis} as quaternions`,
    `const q = ${factor(turns[0])}`,
    `  .multiply(${factor(turns[1])})`,
    `  .multiply(${factor(turns[2])});`,
    '// mesh.quaternion.copy(q);',
  ].join('\n');
}

/**
 * gl-matrix's quat.rotateX/Y/Z(out, a, rad) multiply on the right (a · R_axis), so three
 * calls in product order build any of the 24 sequences.
 * @param {ArrayLike<number>} angles degrees
 * @param {string} seq
 * @returns {string}
 */
export function glMatrixSnippet(angles, seq) {
  const turns = productOrder(angles, seq);
  return [
    "import { quat } from 'gl-matrix';",
    '',
    'const deg = Math.PI / 180;',
    `// '${seq}' = R${turns[0].axis}·R${turns[1].axis}·R${turns[2].axis}; each rotate* multiplies on the right`,
    'const q = quat.create();',
    ...turns.map((t) => `quat.rotate${t.axis}(q, q, ${num(t.angle)} * deg);`),
    '// mat4.fromQuat(modelMatrix, q);',
  ].join('\n');
}

/**
 * The snippet for one library.
 * @param {'gyrogl' | 'three' | 'gl-matrix'} library
 * @param {ArrayLike<number>} angles degrees
 * @param {string} seq
 * @returns {string}
 */
export function snippet(library, angles, seq) {
  if (library === 'gyrogl') return gyroglSnippet(angles, seq);
  if (library === 'three') return threeSnippet(angles, seq);
  if (library === 'gl-matrix') return glMatrixSnippet(angles, seq);
  throw new RangeError(`snippets.js snippet: library is ${JSON.stringify(library)}; expected one of ${LIBRARIES.join(', ')}`);
}

function describe(seq) {
  const axes = [...seq.toLowerCase()].map((a) => AXIS_NAME[a]);
  return seq === seq.toUpperCase()
    ? `intrinsic, R = R${axes[0]}·R${axes[1]}·R${axes[2]}`
    : `extrinsic (fixed axes), R = R${axes[2]}·R${axes[1]}·R${axes[0]}`;
}

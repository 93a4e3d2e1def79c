// Type test for gyrogl/math as a consumer sees it (through the generated types/): indexed
// components are numbers, and the Euler sequence is the union of the 24 valid strings.
// Run: npm run types && npx tsc -p test/types/tsconfig.math.json
import { Quat, Vec2, Vec3, Vec4, Mat3, Mat4, Euler, Color, quatFromEuler, mat4FromEuler, eulerFromQuat, eulerFromMat4, isGimbalLocked, parseSequence, EULER_SEQUENCES } from 'gyrogl/math';
import type { EulerSequence } from 'gyrogl/math';
import type { EulerSequence as EulerSequenceFromMain } from 'gyrogl';

const q = new Quat();
const v2 = new Vec2();
const v3 = new Vec3();
const v4 = new Vec4();
const m3 = new Mat3();
const m4 = new Mat4();
const e = new Euler();
const c = new Color();

// Indexed components are numbers, not any: each line would fail if they were strings.
const n: number = q[0] + v2[0] + v3[0] + v4[0] + m3[0] + m4[15] + e[0] + c[0];
// @ts-expect-error a component is a number, not a string
const s: string = q[0];
// @ts-expect-error a component is a number, not a string
const s3: string = v3[1];
// @ts-expect-error a component is a number, not a string
const sm: string = m4[0];
// @ts-expect-error a component is a number, not a string
const se: string = e[2];

// Every function that takes a sequence takes the union.
const seq: EulerSequence = 'zxz';
const same: EulerSequenceFromMain = seq;
quatFromEuler([0, 0, 0, 1], [0, 0, 0], 'YXZ');
mat4FromEuler(new Array(16), [0, 0, 0], 'zyx');
eulerFromQuat([0, 0, 0], q, same);
eulerFromMat4([0, 0, 0], m4, 'XYX');
isGimbalLocked([0, 0, 0], 'yzy');
parseSequence('ZXZ');
const all: ReadonlyArray<EulerSequence> = EULER_SEQUENCES;
// @ts-expect-error 'abc' is not an Euler sequence
quatFromEuler([0, 0, 0, 1], [0, 0, 0], 'abc');
// @ts-expect-error mixed case is not an Euler sequence
mat4FromEuler(new Array(16), [0, 0, 0], 'XyZ');
// @ts-expect-error 'abc' is not an Euler sequence
const bad: EulerSequence = 'abc';
// @ts-expect-error a plain string is not known to be a sequence
isGimbalLocked([0, 0, 0], String('xyz'));

export { n, s, s3, sm, se, all, bad };

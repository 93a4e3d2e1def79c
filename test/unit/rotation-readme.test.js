// The README's rotation recipes run as written (imports bound to src/math/index.js), and do
// what their comments say.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import * as gyroglMath from '../../src/math/index.js';
import { rotate, unit, rotDist, dist3 } from './rotation-oracles.js';

const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');
const section = readme.slice(readme.indexOf('### Recipes: rotations'), readme.indexOf('## The library'));
const blocks = [...section.matchAll(/```js\n([\s\S]*?)```/g)].map((m) => m[1]);

/** Runs a snippet with `import { … } from 'gyrogl/math'` bound to the source; returns its locals. */
function run(code, names) {
  const body = code.replace(
    /^import \{([^}]*)\} from 'gyrogl\/math';$/m,
    (_, list) => `const {${list}} = lib;`,
  );
  expect(body).not.toMatch(/^import /m);
  // eslint-disable-next-line no-new-func
  return new Function('lib', `${body}\nreturn { ${names.join(', ')} };`)(gyroglMath);
}

describe('README rotation recipes', () => {
  it('has the three recipes', () => {
    expect(blocks).toHaveLength(3);
  });

  it('point the nose at a target: one step of at most 2·dt rad towards lookRotation', () => {
    const { plane, want, target } = run(blocks[0], ['plane', 'want', 'target']);
    expect(dist3(rotate(want, [0, 0, 1]), unit([4, 1, -3]))).toBeLessThan(1e-12);
    expect(new gyroglMath.Quat().angleTo(plane.quaternion)).toBeCloseTo(2 / 60, 12);
    expect(target).toEqual([4, 2, -3]);
  });

  it('average noisy orientations; fit one to directions', () => {
    const { mean, fit, residual } = run(blocks[1], ['mean', 'fit', 'residual']);
    expect(rotDist(mean, unit([0, 0.7, 0, 0.714]))).toBeLessThan(0.02);
    expect(dist3(rotate(fit, [1, 0, 0]), [0, 0, -1])).toBeLessThan(1e-12);
    expect(dist3(rotate(fit, [0, 0, 1]), [1, 0, 0])).toBeLessThan(1e-12);
    expect(residual).toBeLessThan(1e-12);
  });

  it('a smooth keyframe path', () => {
    const { q, omega, spline } = run(blocks[2], ['q', 'omega', 'spline']);
    expect(Math.hypot(...q)).toBeCloseTo(1, 12);
    expect(omega.every(Number.isFinite)).toBe(true);
    expect(rotDist(spline.at(2.5, [0, 0, 0, 0]), unit([0.5, 0.5, 0.5, 0.5]))).toBeLessThan(1e-12);
  });
});

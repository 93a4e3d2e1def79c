#!/usr/bin/env python3
"""Reference values from scipy.spatial.transform for the rotation-toolkit tests.

Writes test/fixtures/scipy/rotations.json (committed, so `npm test` needs no Python).
Seeded: running it again with the same scipy gives the same file. Quaternions are scalar-last
[x, y, z, w], as gyrogl stores them. Run: python3 scripts/make-scipy-fixtures.py
"""
import json
import os

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

rng = np.random.default_rng(20261217)
OUT = os.path.join(os.path.dirname(__file__), '..', 'test', 'fixtures', 'scipy', 'rotations.json')


def unit_quats(n):
    return Rotation.random(n, random_state=rng).as_quat()


def lst(a):
    return np.asarray(a, dtype=float).tolist()


def rotation_vectors():
    quats = unit_quats(200)
    # signs flipped on some, angles near 0 and near pi, a non-unit length
    quats[::3] *= -1
    small = Rotation.from_rotvec(rng.normal(size=(20, 3)) * 10.0 ** rng.uniform(-12, -2, size=(20, 1)))
    near_pi = Rotation.from_rotvec([v / np.linalg.norm(v) * (np.pi - 10.0 ** -k) for k, v in
                                    zip(rng.uniform(2, 9, size=20), rng.normal(size=(20, 3)))])
    quats = np.vstack([quats, small.as_quat(), near_pi.as_quat()])
    vecs_in = np.vstack([rng.normal(size=(100, 3)) * 3,
                         rng.normal(size=(20, 3)) * 10.0 ** rng.uniform(-12, -3, size=(20, 1))])
    return {
        'quats': lst(quats),
        'rotvecs': lst(Rotation.from_quat(quats).as_rotvec()),
        'fromRotvec': {'rotvecs': lst(vecs_in), 'quats': lst(Rotation.from_rotvec(vecs_in).as_quat())},
    }


def angles():
    p = unit_quats(200)
    # half near the first: tiny angles, where acos of a dot product fails
    q = unit_quats(200)
    close = Rotation.from_quat(p[:100]) * Rotation.from_rotvec(
        rng.normal(size=(100, 3)) * 10.0 ** rng.uniform(-10, -1, size=(100, 1)))
    q[:100] = close.as_quat()
    angle = (Rotation.from_quat(q).inv() * Rotation.from_quat(p)).magnitude()
    return {'p': lst(p), 'q': lst(q), 'angle': lst(angle)}


def increasing_times(n):
    return np.cumsum(rng.uniform(0.2, 2.0, size=n)) - 1.0


def slerps():
    cases = []
    for n in (2, 3, 8):
        times = increasing_times(n)
        keys = unit_quats(n)
        keys[1::2] *= -1  # the sign of a key must not matter
        s = Slerp(times, Rotation.from_quat(keys))
        t = np.concatenate([[times[0], times[-1]], times[1:-1], rng.uniform(times[0], times[-1], 40)])
        cases.append({'times': lst(times), 'quats': lst(keys), 't': lst(t), 'out': lst(s(t).as_quat())})
    return cases


def means():
    cases = []
    for n, noise, weighted in ((5, 0.1, False), (30, 0.3, True), (12, 0.05, True), (2, 0.5, False)):
        center = Rotation.random(random_state=rng)
        r = center * Rotation.from_rotvec(rng.normal(size=(n, 3)) * noise)
        q = r.as_quat()
        q[::2] *= -1  # sign-blind
        w = rng.uniform(0.1, 3.0, size=n) if weighted else None
        m = Rotation.from_quat(q).mean(weights=w)
        cases.append({'quats': lst(q), 'weights': None if w is None else lst(w), 'mean': lst(m.as_quat())})
    return cases


def aligns():
    cases = []
    for n, noise, weighted in ((1, 0.0, False), (2, 0.05, False), (5, 0.1, True), (40, 0.2, True), (3, 0.0, False)):
        r = Rotation.random(random_state=rng)
        b = rng.normal(size=(n, 3)) * rng.uniform(0.5, 3.0, size=(n, 1))
        a = r.apply(b) + rng.normal(size=(n, 3)) * noise
        w = rng.uniform(0.1, 2.0, size=n) if weighted else None
        est, rssd = Rotation.align_vectors(a, b, weights=w)
        cases.append({'a': lst(a), 'b': lst(b), 'weights': None if w is None else lst(w),
                      'quat': lst(est.as_quat()), 'rssd': float(rssd)})
    return cases


def splines():
    cases = []
    for n, spread in ((2, 1.0), (3, 0.8), (6, 1.2), (10, 0.5)):
        times = increasing_times(n)
        # keys a random walk, so consecutive keys are less than pi apart
        steps = Rotation.from_rotvec(rng.normal(size=(n, 3)) * spread)
        keys = Rotation.random(random_state=rng)
        quats = [keys.as_quat()]
        for k in range(1, n):
            keys = keys * steps[k]
            quats.append(keys.as_quat())
        quats = np.array(quats)
        spline = RotationSpline(times, Rotation.from_quat(quats))
        t = np.concatenate([times, rng.uniform(times[0], times[-1], 60)])
        cases.append({
            'times': lst(times), 'quats': lst(quats), 't': lst(t),
            'out': lst(spline(t).as_quat()),
            'angularVelocity': lst(spline(t, 1)),
        })
    return cases


def main():
    data = {
        'generator': 'scripts/make-scipy-fixtures.py',
        'scipy': scipy.__version__,
        'numpy': np.__version__,
        'seed': 20261217,
        'convention': 'quaternions [x, y, z, w] (scalar last), active rotations',
        'rotationVectors': rotation_vectors(),
        'angles': angles(),
        'slerp': slerps(),
        'mean': means(),
        'alignVectors': aligns(),
        'rotationSpline': splines(),
    }
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, 'w') as f:
        json.dump(data, f, indent=1)
        f.write('\n')
    print('wrote', os.path.normpath(OUT), 'with scipy', scipy.__version__)


if __name__ == '__main__':
    main()

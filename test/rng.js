// A seeded generator (mulberry32) for the Node side of the tests and for the bench: the same
// inputs on every run, so a failure replays from its seed. Plain ESM, no imports.

/**
 * Numbers in [0, 1) from `seed`, the same sequence for the same seed.
 * @param {number} seed an integer (taken modulo 2^32)
 * @returns {() => number}
 */
export function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

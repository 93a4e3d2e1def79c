// The median the benchmarks report (of samples, rounds and processes).

/**
 * @param {number[]} xs
 * @returns {number} the middle value, or the mean of the two middle values
 */
export function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  const n = s.length;
  return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
}

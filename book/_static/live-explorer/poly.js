// Polynomial arithmetic on plain arrays of float64 coefficients in ascending
// powers of s (a[i] multiplies s**i), mirroring iwmlib/polynomials.py.

/** Product of two polynomials. */
export function polyMul(a, b) {
  const out = new Array(a.length + b.length - 1).fill(0);
  for (let i = 0; i < a.length; i++) {
    const ai = a[i];
    for (let j = 0; j < b.length; j++) out[i + j] += ai * b[j];
  }
  return out;
}

/** Sum of two polynomials of possibly different degree. */
export function polyAdd(a, b) {
  const out = new Array(Math.max(a.length, b.length)).fill(0);
  for (let i = 0; i < a.length; i++) out[i] += a[i];
  for (let i = 0; i < b.length; i++) out[i] += b[i];
  return out;
}

/** Substitute s -> factor * s: coefficient i times factor**i. */
export function polyScale(a, factor) {
  return a.map((v, i) => v * Math.pow(factor, i));
}

/** Coefficients of a(-s). */
export function polyMirror(a) {
  return a.map((v, i) => (i % 2 ? -v : v));
}

/**
 * Cancel powers of s common to p and q and drop exactly-zero leading terms
 * (iwmlib.polynomials.cancel_common_s for a single design).
 */
export function cancelCommonS(p, q) {
  while (p.length > 1 && q.length > 1 && p[0] === 0 && q[0] === 0) {
    p = p.slice(1);
    q = q.slice(1);
  }
  while (p.length > 1 && p[p.length - 1] === 0) p = p.slice(0, -1);
  while (q.length > 1 && q[q.length - 1] === 0) q = q.slice(0, -1);
  return [p, q];
}

// Exact rational arithmetic (BigInt) on the floats of a polynomial route, for
// the rare designs that the float route cannot certify: the exact Routh
// (Hurwitz) test and the exact H2 spectral split of iwmlib/exact.py. Each
// float is taken as the dyadic rational m 2^e it represents, so the verdicts
// and values are exact for the coefficients as given (up to the final
// rounding of one quotient to float64).

const F64 = new Float64Array(1);
const U32 = new Uint32Array(F64.buffer);
const LITTLE = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

/** [m, e] with x = m 2^e exactly, m a BigInt (odd, or 0n) and e an integer. */
export function floatToDyadic(x) {
  if (!Number.isFinite(x)) throw new RangeError(`not a finite number: ${x}`);
  if (x === 0) return [0n, 0];
  F64[0] = x;
  const hi = U32[LITTLE ? 1 : 0];
  const lo = U32[LITTLE ? 0 : 1];
  const biased = (hi >>> 20) & 0x7ff;
  let mant = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  let exp;
  if (biased === 0) exp = -1074; // subnormal
  else {
    mant |= 1n << 52n;
    exp = biased - 1075;
  }
  while ((mant & 1n) === 0n) {
    mant >>= 1n;
    exp += 1;
  }
  return [x < 0 ? -mant : mant, exp];
}

/** Integers I_i and a common exponent E with values[i] = I_i 2^E exactly. */
function toCommonIntegers(values) {
  const parts = values.map(floatToDyadic);
  let low = Infinity;
  for (const [m, e] of parts) if (m !== 0n) low = Math.min(low, e);
  if (low === Infinity) low = 0;
  return [parts.map(([m, e]) => (m === 0n ? 0n : m << BigInt(e - low))), low];
}

function bitLength(x) {
  return x === 0n ? 0 : x.toString(2).length; // x > 0 here
}

/** The float64 nearest (to ~1e-19 relative) to (num / den) 2^exp, BigInts num, den. */
export function ratioToFloat(num, den, exp) {
  if (den === 0n) throw new RangeError("division by zero");
  if (num === 0n) return 0;
  const negative = (num < 0n) !== (den < 0n);
  if (num < 0n) num = -num;
  if (den < 0n) den = -den;
  const shift = 64 - (bitLength(num) - bitLength(den));
  const q = shift >= 0 ? (num << BigInt(shift)) / den : num / (den << BigInt(-shift));
  let value = Number(q);
  let e = exp - shift;
  while (e > 1000) { value *= 2 ** 1000; e -= 1000; }
  while (e < -1000) { value *= 2 ** -1000; e += 1000; }
  value *= 2 ** e;
  return negative ? -value : value;
}

/**
 * Exact Routh-Hurwitz test of ascending float coefficients: true if every
 * root has Re < 0 (iwmlib.indices.rational.is_hurwitz). The leading principal minors of
 * the Hurwitz matrix are the pivots of a fraction-free (Bareiss) elimination
 * without row exchanges; all must be positive.
 */
export function isHurwitzExact(coefficients) {
  let d = coefficients.slice().reverse(); // descending
  while (d.length && d[0] === 0) d.shift();
  if (d.length < 2) return d.length === 1;
  if (d[0] < 0) d = d.map((v) => -v);
  const [ints] = toCommonIntegers(d);
  const n = ints.length - 1;
  const H = [];
  for (let i = 0; i < n; i++) {
    const row = [];
    for (let j = 0; j < n; j++) {
      const idx = 2 * j - i + 1;
      row.push(idx >= 0 && idx <= n ? ints[idx] : 0n);
    }
    H.push(row);
  }
  let prev = 1n;
  for (let k = 0; k < n; k++) {
    const pivot = H[k][k];
    if (pivot <= 0n) return false;
    for (let i = k + 1; i < n; i++) {
      const f = H[i][k];
      for (let j = k + 1; j < n; j++) H[i][j] = (H[i][j] * pivot - f * H[k][j]) / prev;
      H[i][k] = 0n;
    }
    prev = pivot;
  }
  return true;
}

/**
 * (1/2 pi) int |N/D|^2 dw for several numerators, exactly (iwmlib.indices.rational.h2_squared_exact):
 * the spectral split N(s)N(-s) = D(s)X(-s) + D(-s)X(s), ||N/D||^2 = x_{n-1}/d_n,
 * with x_{n-1} from one fraction-free elimination of the augmented system.
 *
 * @param {number[][]} numerators ascending coefficients, degree below that of D
 * @param {number[]} denominator ascending coefficients of a Hurwitz D
 * @returns {number[]}
 */
export function h2SquaredExact(numerators, denominator) {
  const n = denominator.length - 1;
  const [A, E] = toCommonIntegers(denominator);
  const cols = numerators.length;
  const rows = [];
  for (let m = 0; m < n; m++) {
    const row = [];
    for (let j = 0; j < n; j++) {
      const k = 2 * m - j;
      row.push(k >= 0 && k <= n ? (j % 2 ? -2n : 2n) * A[k] : 0n);
    }
    rows.push(row);
  }
  const exps = [];
  numerators.forEach((num) => {
    const padded = num.slice(0, n).concat(new Array(Math.max(0, n - num.length)).fill(0));
    const [B, F] = toCommonIntegers(padded);
    exps.push(2 * F);
    for (let m = 0; m < n; m++) {
      let total = 0n;
      for (let i = Math.max(0, 2 * m - n + 1); i < Math.min(n, 2 * m + 1); i++) {
        const term = B[i] * B[2 * m - i];
        total += i % 2 ? -term : term;
      }
      rows[m].push(total);
    }
  });
  const width = n + cols;
  let prev = 1n;
  for (let k = 0; k < n; k++) {
    let p = k;
    while (p < n && rows[p][k] === 0n) p++;
    if (p === n) throw new RangeError("singular spectral-split system (D is not Hurwitz)");
    if (p !== k) [rows[k], rows[p]] = [rows[p], rows[k]];
    const pivot = rows[k][k];
    for (let i = k + 1; i < n; i++) {
      const f = rows[i][k];
      for (let j = k + 1; j < width; j++) rows[i][j] = (rows[i][j] * pivot - f * rows[k][j]) / prev;
      rows[i][k] = 0n;
    }
    prev = pivot;
  }
  const det = rows[n - 1][n - 1];
  // x_{n-1} = rows[n-1][n+c] / det * 2^(2F - E); result = x_{n-1} / (A_n 2^E)
  return numerators.map((_, c) => ratioToFloat(rows[n - 1][n + c], det * A[n], exps[c] - 2 * E));
}

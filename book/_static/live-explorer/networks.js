// Absorber networks (series/parallel trees of springs k/s, dampers c and
// inerters b s), mirroring iwmlib/networks.py: symbols, removable parallel
// springs and the admittance Y(s) = p(s)/q(s) as polynomials.
import { polyAdd, polyMul, cancelCommonS } from "./poly.js";

function* walkElements(tree) {
  if (tree.children) for (const child of tree.children) yield* walkElements(child);
  else yield tree;
}

/** Element symbols of a tree in order of first appearance. */
export function treeSymbols(tree) {
  const seen = [];
  for (const el of walkElements(tree)) if (!seen.includes(el.symbol)) seen.push(el.symbol);
  return seen;
}

/** Symbols of springs in parallel with the rest of the whole network (may be 0). */
export function removableSymbols(tree) {
  if (tree.type !== "parallel") return [];
  const counts = {};
  for (const el of walkElements(tree)) counts[el.symbol] = (counts[el.symbol] || 0) + 1;
  return tree.children.filter((ch) => ch.type === "spring" && counts[ch.symbol] === 1).map((ch) => ch.symbol);
}

function elementRational(tree, values) {
  const v = values[tree.symbol];
  if (tree.type === "spring") return [[v], [0, 1]]; // k / s
  if (tree.type === "damper") return [[v], [1]]; // c
  if (tree.type === "inerter") return [[0, v], [1]]; // b s
  throw new Error(`unknown element type ${tree.type}`);
}

function treeRational(tree, values) {
  if (!tree.children) return elementRational(tree, values);
  let [p, q] = treeRational(tree.children[0], values);
  for (const child of tree.children.slice(1)) {
    const [p2, q2] = treeRational(child, values);
    const cross = polyAdd(polyMul(p, q2), polyMul(p2, q));
    if (tree.type === "parallel") [p, q] = [cross, polyMul(q, q2)];
    else [p, q] = [polyMul(p, p2), cross]; // series: Y1 Y2 / (Y1 + Y2)
    [p, q] = cancelCommonS(p, q);
  }
  return [p, q];
}

/**
 * Admittance Y(s) = p(s)/q(s) [N s/m] of a tree with element values
 * {symbol: value} (stiffness [N/m], damping [N s/m], inertance [kg]); a
 * removable spring of value exactly 0 is dropped (iwmlib.networks.rational).
 */
export function admittanceRational(tree, values) {
  const zeros = removableSymbols(tree).filter((sym) => values[sym] === 0);
  if (zeros.length) {
    const kept = tree.children.filter((ch) => !(ch.type === "spring" && zeros.includes(ch.symbol)));
    tree = kept.length === 1 ? kept[0] : { type: "parallel", children: kept };
  }
  const [p, q] = treeRational(tree, values);
  return cancelCommonS(p, q);
}

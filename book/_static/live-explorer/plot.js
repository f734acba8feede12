// Hand-written SVG log-log plots (no plotting library).
const SVG_NS = "http://www.w3.org/2000/svg";

function svgElement(name, attrs = {}, text = null) {
  const el = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  if (text !== null) el.textContent = text;
  return el;
}

function decadeLabel(e) {
  return e === 0 ? "1" : e === 1 ? "10" : `1e${e}`;
}

/**
 * A log-log plot in `container`: returns {update(curves)} where curves is a
 * list of {y: number[], dashed: bool, color: string, label: string} over the
 * fixed abscissae `x`.
 *
 * @param {HTMLElement} container
 * @param {{x: number[], title: string, xlabel: string, ylabel: string, band: number|null}} opts
 */
export function createLogLogPlot(container, opts) {
  const width = 360;
  const height = 250;
  const m = { left: 58, right: 10, top: 24, bottom: 40 };
  const pw = width - m.left - m.right;
  const ph = height - m.top - m.bottom;
  const svg = svgElement("svg", { viewBox: `0 0 ${width} ${height}`, class: "iwm-lx-plot", role: "img", "aria-label": opts.title });
  const x0 = Math.log10(opts.x[0]);
  const x1 = Math.log10(opts.x[opts.x.length - 1]);
  const px = (x) => m.left + ((Math.log10(x) - x0) / (x1 - x0)) * pw;
  svg.appendChild(svgElement("text", { x: m.left + pw / 2, y: 15, "text-anchor": "middle", class: "iwm-lx-title" }, opts.title));
  if (opts.band !== null && opts.band < opts.x[opts.x.length - 1]) {
    svg.appendChild(svgElement("rect", { x: px(opts.band), y: m.top, width: m.left + pw - px(opts.band), height: ph, class: "iwm-lx-band" }));
  }
  const grid = svgElement("g", { class: "iwm-lx-grid" });
  svg.appendChild(grid);
  const lines = svgElement("g", {});
  svg.appendChild(lines);
  svg.appendChild(svgElement("rect", { x: m.left, y: m.top, width: pw, height: ph, class: "iwm-lx-frame" }));
  for (let e = Math.ceil(x0); e <= Math.floor(x1); e++) {
    const x = px(10 ** e);
    svg.appendChild(svgElement("line", { x1: x, x2: x, y1: m.top, y2: m.top + ph, class: "iwm-lx-gridline" }));
    svg.appendChild(svgElement("text", { x, y: m.top + ph + 14, "text-anchor": "middle", class: "iwm-lx-tick" }, decadeLabel(e)));
  }
  svg.appendChild(svgElement("text", { x: m.left + pw / 2, y: height - 6, "text-anchor": "middle", class: "iwm-lx-label" }, opts.xlabel));
  svg.appendChild(svgElement("text", { x: 12, y: m.top + ph / 2, "text-anchor": "middle", class: "iwm-lx-label",
    transform: `rotate(-90 12 ${m.top + ph / 2})` }, opts.ylabel));
  container.appendChild(svg);
  let range = null;
  const paths = [];

  function drawGrid(lo, hi) {
    grid.replaceChildren();
    const step = Math.max(1, Math.ceil((hi - lo) / 6));
    for (let e = lo; e <= hi; e += step) {
      const y = m.top + ph - ((e - lo) / (hi - lo)) * ph;
      grid.appendChild(svgElement("line", { x1: m.left, x2: m.left + pw, y1: y, y2: y, class: "iwm-lx-gridline" }));
      grid.appendChild(svgElement("text", { x: m.left - 4, y: y + 3, "text-anchor": "end", class: "iwm-lx-tick" }, decadeLabel(e)));
    }
  }

  function update(curves) {
    let lo = Infinity;
    let hi = -Infinity;
    for (const c of curves) for (const v of c.y) if (v > 0 && Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    if (!(lo < hi)) { lo = 1e-3; hi = 1e3; }
    const elo = Math.floor(Math.log10(lo));
    const ehi = Math.max(Math.ceil(Math.log10(hi)), elo + 1);
    if (!range || range[0] !== elo || range[1] !== ehi) { range = [elo, ehi]; drawGrid(elo, ehi); }
    const py = (v) => m.top + ph - ((Math.log10(v) - elo) / (ehi - elo)) * ph;
    curves.forEach((c, i) => {
      if (!paths[i]) { paths[i] = svgElement("path", { fill: "none" }); lines.appendChild(paths[i]); }
      let d = "";
      let pen = false;
      c.y.forEach((v, j) => {
        if (v > 0 && Number.isFinite(v)) { d += `${pen ? "L" : "M"}${px(opts.x[j]).toFixed(1)},${py(v).toFixed(1)}`; pen = true; }
        else pen = false;
      });
      const p = paths[i];
      if (p.getAttribute("d") !== d) p.setAttribute("d", d); // the default design's curve does not change
      p.setAttribute("stroke", c.color);
      p.setAttribute("stroke-width", c.dashed ? "1.4" : "1.8");
      if (c.dashed) p.setAttribute("stroke-dasharray", "5 3"); else p.removeAttribute("stroke-dasharray");
      p.setAttribute("data-curve", c.label);
    });
    for (let i = curves.length; i < paths.length; i++) paths[i].setAttribute("d", "");
  }
  return { update, svg };
}

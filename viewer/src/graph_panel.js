// The 2-D panel of the roadmap's abstract connectivity graph (paper Fig. 9d-f): the joint graph, the
// terrestrial-only graph (no air nodes) and the air-only graph (links that touch the air), with nodes
// numbered as in the roadmap file (0 = start, 1 = goal) and coloured by label.
import { labelColour } from './colours.js';

const SVG = 'http://www.w3.org/2000/svg';

function el(name, attrs, parent) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

/// Which edges belong to each mode graph.
export function modeEdges(nodes, edges, mode) {
  const air = (i) => nodes[i].label === -2;
  if (mode === 'ground') return edges.filter(([a, b]) => !air(a) && !air(b));
  if (mode === 'air') return edges.filter(([a, b]) => air(a) || air(b));
  return edges;
}

/// A deterministic spring layout started from the nodes' top-down positions, in [0, 1]^2.
function layout(nodes, edges) {
  const n = nodes.length;
  const xs = nodes.map((p) => p.p.x);
  const ys = nodes.map((p) => p.p.y);
  const span = (a) => Math.max(1e-9, Math.max(...a) - Math.min(...a));
  const sx = span(xs);
  const sy = span(ys);
  const mx = Math.min(...xs);
  const my = Math.min(...ys);
  const pos = nodes.map((p) => [(p.p.x - mx) / sx, (p.p.y - my) / sy]);
  if (n > 400 || n < 3) return pos;
  const k = 0.6 / Math.sqrt(n);
  for (let it = 0; it < 120; ++it) {
    const f = pos.map(() => [0, 0]);
    for (let i = 0; i < n; ++i)
      for (let j = i + 1; j < n; ++j) {
        const dx = pos[i][0] - pos[j][0];
        const dy = pos[i][1] - pos[j][1];
        const d2 = Math.max(dx * dx + dy * dy, 1e-6);
        const r = (k * k) / d2;
        f[i][0] += dx * r; f[i][1] += dy * r; f[j][0] -= dx * r; f[j][1] -= dy * r;
      }
    edges.forEach(([a, b]) => {
      const dx = pos[a][0] - pos[b][0];
      const dy = pos[a][1] - pos[b][1];
      const d = Math.sqrt(dx * dx + dy * dy) + 1e-9;
      const s = d / k;
      f[a][0] -= dx * s * 0.1; f[a][1] -= dy * s * 0.1; f[b][0] += dx * s * 0.1; f[b][1] += dy * s * 0.1;
    });
    const step = 0.02 * (1 - it / 120);
    pos.forEach((p, i) => {
      const l = Math.hypot(f[i][0], f[i][1]) + 1e-12;
      p[0] += (f[i][0] / l) * Math.min(step, l);
      p[1] += (f[i][1] / l) * Math.min(step, l);
    });
  }
  const px = pos.map((p) => p[0]);
  const py = pos.map((p) => p[1]);
  const ax = Math.min(...px);
  const ay = Math.min(...py);
  const bx = span(px);
  const by = span(py);
  return pos.map((p) => [(p[0] - ax) / bx, (p[1] - ay) / by]);
}

/// Builds the panel into `host`; returns the number of nodes and edges drawn per mode.
export function buildGraphPanel(host, nodes, edges) {
  const W = 300;
  const H = 220;
  const pad = 14;
  const tabs = document.createElement('div');
  tabs.className = 'tg-tabs';
  host.appendChild(tabs);
  const svg = el('svg', { viewBox: `0 0 ${W} ${H}`, width: W, height: H, id: 'tg-graph' }, host);
  const pos = layout(nodes, edges).map(([x, y]) => [pad + x * (W - 2 * pad), H - pad - y * (H - 2 * pad)]);
  const counts = {};
  function draw(mode) {
    while (svg.firstChild) svg.removeChild(svg.firstChild);
    const es = modeEdges(nodes, edges, mode);
    const used = new Set();
    es.forEach(([a, b]) => {
      used.add(a);
      used.add(b);
      el('line', { x1: pos[a][0], y1: pos[a][1], x2: pos[b][0], y2: pos[b][1], class: 'tg-graph-edge',
        stroke: nodes[a].label === nodes[b].label ? '#777' : '#ff9f1c' }, svg);
    });
    const show = nodes.map((nd, i) => (mode === 'joint' || used.has(i) ? i : -1)).filter((i) => i >= 0);
    show.forEach((i) => {
      const g = el('g', { class: 'tg-graph-node' }, svg);
      const r = nodes.length > 60 ? 3.5 : 7;
      el(nodes[i].bridge ? 'rect' : 'circle', nodes[i].bridge
        ? { x: pos[i][0] - r, y: pos[i][1] - r, width: 2 * r, height: 2 * r, fill: labelColour(nodes[i].label),
          stroke: '#fff', transform: `rotate(45 ${pos[i][0]} ${pos[i][1]})` }
        : { cx: pos[i][0], cy: pos[i][1], r, fill: labelColour(nodes[i].label),
          stroke: i < 2 ? '#ffd400' : '#fff', 'stroke-width': i < 2 ? 2.5 : 1 }, g);
      if (nodes.length <= 60) {
        const t = el('text', { x: pos[i][0], y: pos[i][1] + 3, 'text-anchor': 'middle', class: 'tg-graph-label' }, g);
        t.textContent = String(i);
      }
    });
    counts[mode] = { nodes: show.length, edges: es.length };
    [...tabs.children].forEach((b) => b.classList.toggle('on', b.dataset.mode === mode));
  }
  [['joint', 'joint (9d)'], ['ground', 'ground (9e)'], ['air', 'air (9f)']].forEach(([mode, text]) => {
    const b = document.createElement('button');
    b.textContent = text;
    b.dataset.mode = mode;
    b.onclick = () => draw(mode);
    tabs.appendChild(b);
  });
  ['ground', 'air', 'joint'].forEach(draw);
  return counts;
}

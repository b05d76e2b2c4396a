// Writes plan.json and roadmap.json for scenario.yaml: a hand-made plan (so the viewer tests do
// not depend on the planner), built from docs/tensegrity.md's node table with exact rolls about shared edges.
//   node make_fixture.mjs   (run in tests/data/viz; plain JavaScript, no packages)
import * as fs from 'node:fs';

// --- vectors and quaternions (w, x, y, z) ---
const add = (a, b) => a.map((v, i) => v + b[i]);
const sub = (a, b) => a.map((v, i) => v - b[i]);
const mul = (a, s) => a.map((v) => v * s);
const dot = (a, b) => a.reduce((s, v, i) => s + v * b[i], 0);
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => Math.sqrt(dot(a, a));
const unit = (a) => mul(a, 1 / norm(a));
const qmul = (p, q) => [
  p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
  p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
  p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1],
  p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0],
];
const qaxis = (axis, angle) => [Math.cos(angle / 2), ...mul(unit(axis), Math.sin(angle / 2))];
const qrot = (q, v) => qmul(qmul(q, [0, ...v]), [q[0], -q[1], -q[2], -q[3]]).slice(1);
const canon = (q) => unit(q[0] < 0 ? mul(q, -1) : q);
/// The rotation taking unit a onto unit b.
function qbetween(a, b) {
  const c = cross(a, b);
  const d = dot(a, b);
  if (norm(c) < 1e-12) return d > 0 ? [1, 0, 0, 0] : qaxis(Math.abs(a[0]) < 0.9 ? cross(a, [1, 0, 0]) : cross(a, [0, 1, 0]), Math.PI);
  return qaxis(c, Math.atan2(norm(c), d));
}

// --- the six-bar (docs/tensegrity.md): rod 0.8 m, apex 45 deg ---
const L = 0.8;
const h = L / 2;
const k = Math.sin((45 * Math.PI) / 360) ** 2;
const s = (-2 * k * h + Math.sqrt(4 * k * k * h * h + 8 * k * (1 - 2 * k) * h * h)) / (2 * (1 - 2 * k));
const nodes = [[s, 0, -h], [s, 0, h], [0, h, s], [0, -h, s], [h, s, 0], [-h, s, 0],
  [-s, 0, h], [-s, 0, -h], [0, h, -s], [0, -h, -s], [h, -s, 0], [-h, -s, 0]];
const FACES = [[0, 4, 8], [0, 9, 10], [1, 2, 4], [1, 3, 10], [2, 5, 6], [3, 6, 11], [5, 7, 8], [7, 9, 11],
  [0, 4, 10], [0, 7, 8], [0, 7, 9], [1, 2, 6], [1, 3, 6], [1, 4, 10], [2, 4, 8], [2, 5, 8], [3, 9, 10],
  [3, 9, 11], [5, 6, 11], [5, 7, 11]];
const TAKEOFF = [[0, 9, 10], [7, 9, 11]];
const key = (f) => [...f].sort((a, b) => a - b).join();
const isTakeoff = (f) => TAKEOFF.some((t) => key(t) === key(f));
const neighbours = (f) => FACES.filter((g) => g.filter((n) => f.includes(n)).length === 2);
const world = (pose, n) => add(qrot(pose.rotation, nodes[n]), pose.center);
const outward = (f) => {
  const n = unit(cross(sub(nodes[f[1]], nodes[f[0]]), sub(nodes[f[2]], nodes[f[0]])));
  return dot(n, nodes[f[0]]) > 0 ? n : mul(n, -1);
};

/// Resting pose (docs/scenario.md, Conventions): face down, centre above the circumcentre at xy, yaw from
/// xy to the face's lowest-numbered node.
function resting(face, xy, yaw, height) {
  const r1 = qbetween(outward(face), [0, 0, -1]);
  const low = qrot(r1, nodes[Math.min(...face)]);
  const rot = canon(qmul(qaxis([0, 0, 1], yaw - Math.atan2(low[1], low[0])), r1));
  const z = height - qrot(rot, nodes[face[0]])[2];
  // the circumcentre of a face is the centre's projection, so centre.xy = xy
  return { face: [...face].sort((a, b) => a - b), center: [xy[0], xy[1], z], rotation: rot };
}

/// The exact roll onto `to` about the shared edge, which stays fixed.
function roll(pose, to) {
  const edge = pose.face.filter((n) => to.includes(n));
  const a = world(pose, edge[0]);
  const nw = qrot(pose.rotation, outward(to));
  const q = qbetween(nw, [0, 0, -1]);
  const rotation = canon(qmul(q, pose.rotation));
  const center = add(qrot(q, sub(pose.center, a)), a);
  return { face: [...to].sort((x, y) => x - y), center, rotation };
}

/// The sequence of n rolls (no immediate reversal) that ends on a takeoff face when asked and goes
/// farthest along +x while staying near the start's y.
function bestRolls(start, n, endOnTakeoff) {
  let best = null;
  const walk = (pose, prev, seq) => {
    if (seq.length === n) {
      if (endOnTakeoff && !isTakeoff(pose.face)) return;
      const score = pose.center[0] - start.center[0] - 2 * Math.abs(pose.center[1] - start.center[1]);
      if (!best || score > best.score) best = { score, seq: [...seq] };
      return;
    }
    for (const f of neighbours(pose.face)) {
      if (prev && key(f) === key(prev)) continue;
      seq.push(roll(pose, f));
      walk(seq[seq.length - 1], pose.face, seq);
      seq.pop();
    }
  };
  walk(start, null, []);
  return best.seq;
}

const r6 = (v) => Math.round(v * 1e6) / 1e6;
const vec = (v) => v.map(r6);
const step = (pose, t, primitive) => ({ t: r6(t), primitive, face: pose.face, center: vec(pose.center), rotation: vec(pose.rotation) });

// Segment 1: rolling on the ground to a takeoff face before the wall.
const start = resting([0, 4, 8], [6.5, 7], 0, 0);
const rolls1 = bestRolls(start, 10, true);
const steps1 = [step(start, 0, 'start'), ...rolls1.map((p, i) => step(p, i, 'roll'))];
const takeoff = rolls1[rolls1.length - 1];
const t0 = rolls1.length;

// Segment 2: the flight over the wall onto the plateau (obstacle 1, top at z = 2).
const c0 = takeoff.center;
const land = { face: takeoff.face, rotation: takeoff.rotation, center: [16, 7, 2 + (c0[2] - 0)] };
const c1 = land.center;
const cps = [c0, c0, c0, add(c0, [0, 0, 0.7]), [c0[0], c0[1], 3.8], [c0[0] + 0.9, 7, 4.8], [10.5, 7, 5.1],
  [12.6, 7, 4.9], [15.0, 7, 4.3], [c1[0], c1[1], 3.6], add(c1, [0, 0, 0.6]), c1, c1, c1];
const degree = 3;
const dt = 0.6;
function deBoor(t) {
  const n = cps.length;
  const tc = Math.min(Math.max(t, 0), (n - degree) * dt);
  const span = Math.min(Math.floor(tc / dt) + degree, n - 1);
  const kn = (j) => (j - degree) * dt;
  const d = [];
  for (let j = 0; j <= degree; ++j) d.push(cps[span - degree + j]);
  for (let r = 1; r <= degree; ++r)
    for (let j = degree; j >= r; --j) {
      const i = span - degree + j;
      const al = (tc - kn(i)) / (kn(i + degree - r + 1) - kn(i));
      d[j] = add(mul(d[j - 1], 1 - al), mul(d[j], al));
    }
  return d[degree];
}
const T = (cps.length - degree) * dt;
const samples = [];
const hd = 1e-4;
for (let i = 0; i <= Math.round(T / 0.05); ++i) {
  const t = Math.min(i * 0.05, T);
  const p = deBoor(t);
  const pm = deBoor(Math.max(t - hd, 0));
  const pp = deBoor(Math.min(t + hd, T));
  const span = Math.min(t + hd, T) - Math.max(t - hd, 0);
  const v = mul(sub(pp, pm), 1 / span);
  const a = t - hd < 0 || t + hd > T ? [0, 0, 0] : mul(add(sub(pp, mul(p, 2)), pm), 1 / (hd * hd));
  samples.push({ t: r6(t), p: vec(p), v: vec(v), a: vec(a) });
}

// Segment 3: rolling on the plateau's top.
const rolls3 = bestRolls(land, 4, false);
const t3 = t0 + T;
const steps3 = [step(land, t3, 'start'), ...rolls3.map((p, i) => step(p, t3 + i, 'roll'))];
const end = t3 + rolls3.length;

const travel = (st) => st.slice(1).reduce((s2, x, i) => s2 + Math.hypot(x.center[0] - st[i].center[0], x.center[1] - st[i].center[1]), 0);
let fly = 0;
for (let i = 1; i < samples.length; ++i) fly += norm(sub(samples[i].p, samples[i - 1].p));
const plan = {
  format: 'tensegrone-plan/1',
  scenario: 'viz-wall-plateau',
  scenario_sha256: '',
  status: 'solved',
  seed: 1,
  stopped_by: 'budget',
  robot: { rod_length: L, open_face_apex_deg: 45, nodes_body: nodes.map(vec), takeoff_faces: TAKEOFF,
    bounding_radius: r6(Math.sqrt(h * h + s * s)), primitives: 'geometric' },
  cost: { energy: 0, roll_length_m: r6(travel(steps1) + travel(steps3)), fly_length_m: r6(fly),
    rolls: rolls1.length + rolls3.length, flights: 1, duration_s: r6(end) },
  timing_ms: { world: 0, roadmap: 0, rolling: 0, aerial: 0, total: 0 },
  segments: [
    { mode: 'roll', on: 'ground', steps: steps1 },
    { mode: 'fly', t0: r6(t0), bspline: { degree, knot_interval_s: dt, control_points: cps.map(vec) }, samples },
    { mode: 'roll', on: 1, steps: steps3 },
  ],
};
const e = plan.cost;
e.energy = r6(e.roll_length_m + 3 * e.fly_length_m + 2 * Math.max(0, c1[2] - c0[2]) + 10 + 5);
fs.writeFileSync('plan.json', JSON.stringify(plan).replace(/\},\{/g, '},\n{').replace(/\],"/g, '],\n"') + '\n');

// A small roadmap in the spirit of Fig. 9: ground guards, air guards, plateau guards and bridges.
const N = (p, label, kind = 'guard') => ({ position: p, label, kind });
const hc = c0[2];
const roadmap = {
  format: 'tensegrone-roadmap/1',
  nodes: [
    N([6.5, 7, hc], 'ground'), N([17.5, 7, 2 + hc], 1), N([3, 9, hc], 'ground'), N([8, 4, hc], 'ground'),
    N([8.5, 11, hc], 'ground'), N([9, 7, hc], 'ground', 'bridge'), N([9, 7, 4.5], 'air'), N([12.5, 5, 5], 'air'),
    N([13, 10, 4.8], 'air'), N([16, 7, 2 + hc], 1, 'bridge'), N([16, 7, 4], 'air', 'bridge'), N([5, 11, 2.5 + hc], 2),
    N([5, 11, 4.3], 'air', 'bridge'), N([13, 2, hc], 'ground'), N([21, 3, 1.5 + hc], 5), N([21, 3, 3.5], 'air', 'bridge'),
  ],
  edges: [[0, 2], [0, 3], [0, 4], [0, 5], [3, 5], [4, 5], [5, 6], [6, 7], [6, 8], [7, 10], [8, 10], [10, 9],
    [9, 1], [11, 12], [12, 6], [2, 4], [13, 15], [14, 15], [15, 7]].map(([a, b]) => ({ a, b })),
  guide_paths: [{ graph: 'joint', cost: 0, legs: [
    { mode: 'roll', on: 'ground', cost: 0, polyline: [[6.5, 7, hc], [9, 7, hc]] },
    { mode: 'fly', on: 'air', cost: 0, polyline: [[9, 7, hc], [9, 7, 4.5], [12.5, 5, 5], [16, 7, 4], [16, 7, 2 + hc]] },
    { mode: 'roll', on: 1, cost: 0, polyline: [[16, 7, 2 + hc], [17.5, 7, 2 + hc]] },
  ] }],
};
fs.writeFileSync('roadmap.json', JSON.stringify(roadmap).replace(/\},\{/g, '},\n{') + '\n');
console.log(`plan: ${steps1.length} + ${steps3.length} roll steps, ${samples.length} flight samples, ${cps.length} control points`);

// A simulation trace beside its plan (docs/viewer.md, Trace): the measured centre path, each roll
// step's planned and measured centre joined by its error, and the simulated body's pose over time
// (the C++ side recovered each measured pose's rotation through the rigid model).
import * as THREE from 'three';
import { COLOURS } from './colours.js';

const v3 = (p) => new THREE.Vector3(p[0], p[1], p[2]);

/// Measured poses as {t, center, rotation}, from the compact arrays of tg-trace's path.
export function tracePoses(path) {
  const out = [];
  for (let i = 0; i < path.t.length; ++i) {
    const c = path.center;
    const r = path.rotation;
    out.push({ t: path.t[i], center: new THREE.Vector3(c[3 * i], c[3 * i + 1], c[3 * i + 2]),
      rotation: new THREE.Quaternion(r[4 * i + 1], r[4 * i + 2], r[4 * i + 3], r[4 * i]).normalize() });
  }
  return out;
}

/// The pose at time t: centres interpolated linearly and rotations slerped between samples; held
/// before the first and after the last.
export function tracePoseAt(poses, t) {
  if (!poses.length) return null;
  let lo = 0;
  let hi = poses.length - 1;
  if (t <= poses[0].t) hi = 0;
  else if (t >= poses[hi].t) lo = hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (poses[mid].t <= t) lo = mid;
    else hi = mid;
  }
  const a = poses[lo];
  const b = poses[hi];
  const u = b.t > a.t ? Math.min(Math.max((t - a.t) / (b.t - a.t), 0), 1) : 0;
  return { center: a.center.clone().lerp(b.center, u), rotation: a.rotation.clone().slerp(b.rotation, u) };
}

/// The trace layer: path (a line through every measured centre), planned (ring) and measured (dot)
/// markers of each roll step with the error between them, unexpected contacts (crosses).
export function buildTraceLayer(trace, radius) {
  const group = new THREE.Group();
  group.name = 'trace';
  if (!trace) return { group, poses: [], counts: {} };
  const poses = tracePoses(trace.path);
  const lift = new THREE.Vector3(0, 0, 0.01);
  if (poses.length >= 2) {
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(poses.map((p) => p.center.clone().add(lift))),
      new THREE.LineBasicMaterial({ color: COLOURS.measured, linewidth: 2 }));
    line.name = 'trace-path';
    group.add(line);
  }
  const rolls = trace.rolls || [];
  const dot = new THREE.SphereGeometry(radius * 0.6, 12, 8);
  const ring = new THREE.TorusGeometry(radius * 0.9, radius * 0.18, 6, 20);
  const measured = new THREE.InstancedMesh(dot, new THREE.MeshStandardMaterial({ color: COLOURS.measured }), Math.max(rolls.length, 1));
  const planned = new THREE.InstancedMesh(ring, new THREE.MeshStandardMaterial({ color: COLOURS.planned }), Math.max(rolls.length, 1));
  const m = new THREE.Matrix4();
  const err = [];
  rolls.forEach((r, i) => {
    measured.setMatrixAt(i, m.makeTranslation(...r.measured));
    planned.setMatrixAt(i, m.makeTranslation(...r.planned));
    err.push(...r.planned, ...r.measured);
  });
  measured.count = rolls.length;
  planned.count = rolls.length;
  const errGeom = new THREE.BufferGeometry();
  errGeom.setAttribute('position', new THREE.Float32BufferAttribute(err, 3));
  group.add(measured, planned, new THREE.LineSegments(errGeom, new THREE.LineBasicMaterial({ color: COLOURS.measured })));
  const cross = [];
  (trace.contacts || []).forEach((c) => {
    const p = v3(c.where);
    const s = radius;
    cross.push(p.x - s, p.y, p.z, p.x + s, p.y, p.z, p.x, p.y - s, p.z, p.x, p.y + s, p.z, p.x, p.y, p.z - s, p.x, p.y, p.z + s);
  });
  if (cross.length) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(cross, 3));
    group.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: '#000000' })));
  }
  return { group, poses,
    counts: { trace_points: poses.length, trace_rolls: rolls.length, trace_legs: (trace.legs || []).length,
      trace_contacts: (trace.contacts || []).length } };
}

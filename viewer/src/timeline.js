// The robot's pose along the whole plan (docs/plan.md): rolls as rotations about the edge the
// two faces share (which stays fixed in the world), flights from the trajectory samples with the
// attitude turning only from the takeoff pose to the landing pose.
import { Quaternion, Vector3 } from 'three';

const quat = (q) => new Quaternion(q[1], q[2], q[3], q[0]); // plan: (w, x, y, z)
const vec = (p) => new Vector3(p[0], p[1], p[2]);

function sharedNodes(a, b) {
  return a.filter((n) => b.includes(n));
}

/// One roll from pose p to pose q during [t0, t1]: x(u) = D^u (x_p - pivot) + pivot + u * drift, where
/// D = q p^-1 and pivot the shared edge's midpoint; drift is zero for an exact roll and absorbs the
/// difference for a calibrated primitive.
function rollPiece(p, q, t0, t1, nodesBody) {
  const edge = sharedNodes(p.face, q.face);
  const pivot = new Vector3();
  if (edge.length === 2) {
    for (const n of edge) pivot.add(vec(nodesBody[n]).applyQuaternion(p.rotation).add(p.center));
    pivot.multiplyScalar(0.5);
  } else {
    pivot.copy(p.center);
  }
  const d = q.rotation.clone().multiply(p.rotation.clone().invert());
  const arm = p.center.clone().sub(pivot);
  const drift = q.center.clone().sub(arm.clone().applyQuaternion(d).add(pivot));
  const identity = new Quaternion();
  return {
    t0,
    t1,
    kind: 'roll',
    at(t) {
      const u = t1 > t0 ? Math.min(Math.max((t - t0) / (t1 - t0), 0), 1) : 1;
      const du = identity.clone().slerp(d, u);
      const center = arm.clone().applyQuaternion(du).add(pivot).addScaledVector(drift, u);
      return { center, rotation: du.multiply(p.rotation) };
    },
  };
}

/// A flight: positions interpolated between samples, attitude slerped from takeoff to landing.
function flyPiece(seg, from, to) {
  const samples = seg.samples.map((s) => ({ t: seg.t0 + s.t, p: vec(s.p) }));
  const t0 = samples.length ? samples[0].t : seg.t0;
  const t1 = samples.length ? samples[samples.length - 1].t : seg.t0;
  const r0 = from ? from.rotation : new Quaternion();
  const r1 = to ? to.rotation : r0;
  return {
    t0,
    t1,
    kind: 'fly',
    at(t) {
      let lo = 0;
      let hi = samples.length - 1;
      while (hi - lo > 1) {
        const mid = (lo + hi) >> 1;
        if (samples[mid].t <= t) lo = mid;
        else hi = mid;
      }
      const a = samples[lo];
      const b = samples[hi];
      const u = b.t > a.t ? Math.min(Math.max((t - a.t) / (b.t - a.t), 0), 1) : 0;
      const center = a.p.clone().lerp(b.p, u);
      const f = t1 > t0 ? Math.min(Math.max((t - t0) / (t1 - t0), 0), 1) : 1;
      return { center, rotation: r0.clone().slerp(r1, f) };
    },
  };
}

function stepPose(s) {
  return { t: s.t, face: s.face, center: vec(s.center), rotation: quat(s.rotation).normalize() };
}

/// Pieces in plan order; between pieces the robot holds its last pose.
export function buildTimeline(plan, nodesBody, rollSeconds, startPose) {
  const pieces = [];
  const segments = plan && Array.isArray(plan.segments) ? plan.segments : [];
  const rollPoses = segments.map((s) => (s.mode === 'roll' ? s.steps.map(stepPose) : null));
  const lastPoseBefore = (i) => {
    for (let k = i - 1; k >= 0; --k) if (rollPoses[k] && rollPoses[k].length) return rollPoses[k].at(-1);
    return startPose;
  };
  const firstPoseAfter = (i) => {
    for (let k = i + 1; k < segments.length; ++k) if (rollPoses[k] && rollPoses[k].length) return rollPoses[k][0];
    return null;
  };
  segments.forEach((seg, i) => {
    if (seg.mode === 'roll') {
      const poses = rollPoses[i];
      for (let k = 1; k < poses.length; ++k) {
        const next = k + 1 < poses.length ? poses[k + 1].t : Infinity;
        const t1 = Math.min(poses[k].t + rollSeconds, next > poses[k].t ? next : Infinity);
        pieces.push(rollPiece(poses[k - 1], poses[k], poses[k].t, t1, nodesBody));
      }
    } else if (seg.mode === 'fly' && Array.isArray(seg.samples) && seg.samples.length) {
      pieces.push(flyPiece(seg, lastPoseBefore(i), firstPoseAfter(i)));
    }
  });
  let first = startPose;
  if (rollPoses.length && rollPoses[0] && rollPoses[0].length) first = rollPoses[0][0];
  const start = pieces.length ? Math.min(0, pieces[0].t0) : 0;
  const end = pieces.reduce((m, p) => Math.max(m, p.t1), plan && plan.cost ? plan.cost.duration_s || 0 : 0);
  return {
    start,
    end,
    pieces,
    poseAt(t) {
      let pose = first ? { center: first.center.clone(), rotation: first.rotation.clone() } : null;
      for (const p of pieces) {
        if (t < p.t0) break;
        pose = p.at(Math.min(t, p.t1));
      }
      return pose;
    },
    pieceAt(t) {
      return pieces.find((p) => t >= p.t0 && t <= p.t1) || null;
    },
  };
}

/// Uniform B-spline point (docs/plan.md, Fly segments): knots t_j = (j - p) dt, defined on [0, (n - p) dt];
/// evaluated by de Boor's algorithm.
export function bsplinePoint(controlPoints, degree, dt, t) {
  const n = controlPoints.length;
  const p = degree;
  const tEnd = (n - p) * dt;
  const tc = Math.min(Math.max(t, 0), tEnd);
  let span = Math.min(Math.floor(tc / dt) + p, n - 1); // t_span <= t < t_{span+1}
  if (span < p) span = p;
  const knot = (j) => (j - p) * dt;
  const d = [];
  for (let j = 0; j <= p; ++j) d.push(vec(controlPoints[span - p + j]));
  for (let r = 1; r <= p; ++r) {
    for (let j = p; j >= r; --j) {
      const i = span - p + j;
      const alpha = (tc - knot(i)) / (knot(i + p - r + 1) - knot(i));
      d[j] = d[j - 1].clone().lerp(d[j], alpha);
    }
  }
  return d[p];
}

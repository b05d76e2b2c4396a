// Writes tests/data/viz/trace.json: a hand-made tensegrone-trace/1 (docs/trace.md) for the fixture
// plan, so the viewer's trace tests need no simulator. Two runs: run 1 drifts a little further at
// every roll step (measured = planned + k * (2 cm, 1 cm), yaw + k * 0.5 deg) and reaches the goal;
// run 2 ends its last roll on another face (wrong_face). Run: node make_trace.mjs > trace.json
import * as fs from 'node:fs';
import * as path from 'node:path';

const here = path.dirname(new URL(import.meta.url).pathname);
const plan = JSON.parse(fs.readFileSync(path.join(here, 'plan.json'), 'utf8'));
const nodes = plan.robot.nodes_body;
const r6 = (x) => Math.round(x * 1e6) / 1e6;

function rotate([w, x, y, z], v) { // q v q^-1
  const [vx, vy, vz] = v;
  const tx = 2 * (y * vz - z * vy), ty = 2 * (z * vx - x * vz), tz = 2 * (x * vy - y * vx);
  return [vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz), vz + w * tz + (x * ty - y * tx)];
}
/// docs/scenario.md: the direction from the centre to the face's lowest-numbered node, seen from above.
function yawDeg(step) {
  const n = rotate(step.rotation, nodes[Math.min(...step.face)]);
  return (Math.atan2(n[1], n[0]) * 180) / Math.PI;
}
const pose = (t, c, yaw, face) => ({ t: r6(t), center: c.map(r6), yaw_deg: r6(yaw), face });

function makeRun(run, wrongLast) {
  const rolls = [];
  const path = [];
  let k = 0;
  let flights = [];
  plan.segments.forEach((s, si) => {
    if (s.mode === 'roll') {
      s.steps.forEach((st, i) => {
        const yaw = yawDeg(st);
        const drift = [0.02 * k, 0.01 * k, 0];
        const c = st.center.map((v, j) => v + drift[j]);
        path.push(pose(st.t, c, yaw + 0.5 * k, st.face));
        if (i >= 1) {
          const last = wrongLast && si === plan.segments.length - 1 && i === s.steps.length - 1;
          const face = last ? s.steps[i - 1].face : st.face;
          rolls.push({ segment: si, step: i, planned: { center: st.center, yaw_deg: r6(yaw), face: st.face },
            measured: pose(st.t + 0.9, c, yaw + 0.5 * k, face) });
        }
        ++k;
      });
    } else {
      s.samples.forEach((x, i) => i % 8 === 0 && path.push(pose(s.t0 + x.t, x.p, 0, null)));
      const land = s.samples.at(-1);
      flights.push({ segment: si, max_tracking_error_m: 0.12, rms_tracking_error_m: 0.05,
        landing_face: plan.segments[si + 1].steps[0].face,
        landed: pose(s.t0 + land.t, land.p, 0, plan.segments[si + 1].steps[0].face) });
    }
  });
  path.sort((a, b) => a.t - b.t);
  const verdict = wrongLast ? 'wrong_face' : 'reached';
  const reason = wrongLast ? 'the last roll ended on another face' : '';
  const err = r6(Math.hypot(0.02 * (k - 1), 0.01 * (k - 1)));
  const legs = plan.segments.map((s, si) => ({ segment: si, verdict: si === plan.segments.length - 1 ? verdict : 'reached',
    end_error_m: si === plan.segments.length - 1 ? err : 0.05, reason: si === plan.segments.length - 1 ? reason : '' }));
  return { run, seed: 1000 + run, parameters: { friction: 0.9 + 0.05 * run }, verdict, reason, end_error_m: err,
    rolled_m: plan.cost.roll_length_m, sim_s: plan.cost.duration_s, steps: 10000, legs, rolls, flights,
    unexpected_contacts: wrongLast ? [{ t: 19.5, obstacle: 0, part: 'rod 2', where: [6, 7, 0.2] }] : [], path };
}

const runs = [makeRun(1, false), makeRun(2, true)];
const q = (v) => ({ median: v, p95: v });
const trace = {
  format: 'tensegrone-trace/1', scenario: plan.scenario, scenario_sha256: plan.scenario_sha256,
  plan_sha256: '0'.repeat(64), gait_sha256: '0'.repeat(64), seed: 1, perturb: 'friction=0.9..1.0',
  summary: { runs: 2, success_rate: 0.5, end_error_m: q(runs[0].end_error_m), roll_center_error_m: q(0.1),
    roll_yaw_error_deg: q(3), error_per_10m_rolled_m: q(0.5), sim_s: 2 * plan.cost.duration_s },
  runs,
};
process.stdout.write(JSON.stringify(trace, null, 1) + '\n');

// Checks the viewer's timeline (viewer/src/timeline.js) on a plan, independently of the page: run by
// timeline_test.cpp after bundling with esbuild for node.
//   node timeline_check.bundle.js PLAN.json ROLL_S
// Prints one JSON object: the largest errors found.
import * as fs from 'node:fs';
import { Quaternion, Vector3 } from 'three';
import { bsplinePoint, buildTimeline } from '../../viewer/src/timeline.js';

const plan = JSON.parse(fs.readFileSync(process.argv[2], 'utf8'));
const rollS = Number(process.argv[3]);
const nodes = plan.robot.nodes_body;
const tl = buildTimeline(plan, nodes, rollS, null);
const worldNode = (pose, n) => new Vector3(...nodes[n]).applyQuaternion(pose.rotation).add(pose.center);
const stepPose = (s) => ({ center: new Vector3(...s.center), rotation: new Quaternion(s.rotation[1], s.rotation[2], s.rotation[3], s.rotation[0]) });

const out = { rolls: 0, edge_moved: 0, end_error: 0, below_support: 0, rigid_error: 0, flight_error: 0, bspline_error: 0, pieces: tl.pieces.length };
let piece = 0;
for (const seg of plan.segments) {
  if (seg.mode === 'roll') {
    const support = Math.min(...seg.steps[0].face.map((n) => worldNode(stepPose(seg.steps[0]), n).z));
    for (let k = 1; k < seg.steps.length; ++k, ++piece) {
      ++out.rolls;
      const p = tl.pieces[piece];
      const prev = stepPose(seg.steps[k - 1]);
      const edge = seg.steps[k - 1].face.filter((n) => seg.steps[k].face.includes(n));
      for (let i = 0; i <= 20; ++i) {
        const pose = p.at(p.t0 + ((p.t1 - p.t0) * i) / 20);
        for (const n of edge) out.edge_moved = Math.max(out.edge_moved, worldNode(pose, n).distanceTo(worldNode(prev, n)));
        for (let n = 0; n < 12; ++n) out.below_support = Math.max(out.below_support, support - worldNode(pose, n).z);
        const d01 = worldNode(pose, 0).distanceTo(worldNode(pose, 1));
        out.rigid_error = Math.max(out.rigid_error, Math.abs(d01 - new Vector3(...nodes[0]).distanceTo(new Vector3(...nodes[1]))));
      }
      const end = p.at(p.t1);
      const want = stepPose(seg.steps[k]);
      for (let n = 0; n < 12; ++n) out.end_error = Math.max(out.end_error, worldNode(end, n).distanceTo(worldNode(want, n)));
    }
  } else {
    const p = tl.pieces[piece++];
    const bs = seg.bspline;
    for (const s of seg.samples) {
      out.flight_error = Math.max(out.flight_error, tl.poseAt(seg.t0 + s.t).center.distanceTo(new Vector3(...s.p)));
      out.bspline_error = Math.max(out.bspline_error, bsplinePoint(bs.control_points, bs.degree, bs.knot_interval_s, s.t).distanceTo(new Vector3(...s.p)));
    }
    if (p.kind !== 'fly') out.flight_error = Infinity;
  }
}
console.log(JSON.stringify(out));

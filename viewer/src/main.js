// The tensegrone viewer page (docs/viewer.md; paper Fig. 9-13). Reads the scene (computed by the C++ viz
// module), the plan and the roadmap from the page's JSON script elements and draws them with three.js.
// URL hash options: #t=SECONDS (start time), paused, speed=N, camera=X,Y,Z,TX,TY,TZ (eye and target),
// on=LAYER,... and off=LAYER,... (layer names as in the layer panel's data-layer attributes), follow
// (the camera follows the robot), nofollow, find=ID (start over top ID).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { buildGraphPanel } from './graph_panel.js';
import { COLOURS } from './colours.js';
import { buildEsdf, buildFlights, buildFootprints, buildRoadmap, buildRobot } from './layers.js';
import { buildTimeline } from './timeline.js';
import { buildTraceLayer, tracePoseAt } from './trace.js';
import { buildWorld } from './world_layer.js';
import * as ui from './ui.js';

const errors = (window.__tgErrors = window.__tgErrors || []);

function readJson(id) {
  const el = document.getElementById(id);
  return el ? JSON.parse(el.textContent) : null;
}

function hashOptions() {
  const out = {};
  location.hash.replace(/^#/, '').split('&').filter(Boolean).forEach((kv) => {
    const [k, v] = kv.split('=');
    out[decodeURIComponent(k)] = v === undefined ? true : decodeURIComponent(v);
  });
  return out;
}

function layerOverrides(opts) {
  const force = {};
  const names = (v) => (typeof v === 'string' ? v.split(',').filter(Boolean) : []);
  names(opts.on).forEach((n) => (force[n] = true));
  names(opts.off).forEach((n) => (force[n] = false));
  return force;
}

/// Worlds wider than this (m) get a logarithmic depth buffer (no z-fighting from 5 cm to kilometres)
/// and the camera following the robot by default.
const BIG_WORLD_M = 100;

function worldSpan(scene) {
  const b = scene.bounds;
  return Math.max(b.max[0] - b.min[0], b.max[1] - b.min[1]);
}

function makeRenderer(big) {
  const canvas = document.createElement('canvas');
  canvas.id = 'tg-canvas';
  document.body.appendChild(canvas);
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: !big, preserveDrawingBuffer: true,
    logarithmicDepthBuffer: big });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  return renderer;
}

function makeCamera(scene, renderer) {
  const b = scene.bounds;
  const size = new THREE.Vector3(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]);
  const centre = new THREE.Vector3(b.min[0] + size.x / 2, b.min[1] + size.y / 2, b.min[2]);
  const camera = new THREE.PerspectiveCamera(40, window.innerWidth / window.innerHeight, 0.05, size.length() * 20);
  camera.up.set(0, 0, 1);
  const r = Math.max(size.x, size.y);
  camera.position.set(centre.x - 0.15 * r, centre.y - 1.05 * r, centre.z + 0.85 * r);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.enableDamping = true;
  controls.screenSpacePanning = true;
  controls.update();
  return { camera, controls };
}

function lights(root) {
  root.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 2.0));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(-0.4, -0.7, 1.0);
  root.add(sun);
}

function run() {
  ui.installStyle();
  const status = ui.statusElement();
  const scene = readJson('tg-scene');
  const plan = readJson('tg-plan');
  const roadmap = readJson('tg-roadmap');
  const robot = scene.robot;
  const nodesBody = plan && plan.robot && plan.robot.nodes_body && plan.robot.nodes_body.length === 12
    ? plan.robot.nodes_body : robot.nodes_body;
  const takeoff = plan && plan.robot && plan.robot.takeoff_faces ? plan.robot.takeoff_faces : robot.takeoff_faces;
  const rodLength = Math.hypot(...nodesBody[0].map((c, i) => c - nodesBody[1][i]));

  const trace = readJson('tg-trace');
  const big = worldSpan(scene) > BIG_WORLD_M;
  const renderer = makeRenderer(big);
  const root = new THREE.Scene();
  root.background = new THREE.Color('#f4f6f9');
  lights(root);
  const { camera, controls } = makeCamera(scene, renderer);
  const opts = hashOptions();
  const eye = opts.camera ? String(opts.camera).split(',').map(Number) : [];
  if (eye.length === 6 && eye.every(Number.isFinite)) {
    camera.position.set(eye[0], eye[1], eye[2]);
    controls.target.set(eye[3], eye[4], eye[5]);
    controls.update();
  }

  const b = scene.bounds;
  const markRadius = Math.max(0.08, Math.max(b.max[0] - b.min[0], b.max[1] - b.min[1]) / 250);
  const world = buildWorld(scene);
  const map = buildRoadmap(roadmap, markRadius, b.min[2] + 0.02);
  const flights = buildFlights(plan, markRadius);
  const esdf = buildEsdf(scene.esdf);
  const feet = buildFootprints(plan, nodesBody, takeoff);
  const body = buildRobot({ ...robot, nodes_body: nodesBody }, rodLength);
  const traced = buildTraceLayer(trace, markRadius);
  const simBody = trace ? buildRobot({ ...robot, nodes_body: nodesBody }, rodLength,
    { rod: COLOURS.simRod, cable: COLOURS.measured, opacity: 0.55 }) : null;
  [world.obstacles, world.surfaces, map.group, map.rawGuide, map.region, flights.curves, flights.controls, esdf.group, feet.group, body.group,
    traced.group, simBody && simBody.group].filter(Boolean).forEach((g) => root.add(g));

  const counts = { ...world.counts, ...map.counts, ...flights.counts, ...feet.counts, ...body.counts, ...traced.counts };
  ui.buildHeader(scene, plan, counts);
  const graphHost = map.nodes.length ? ui.buildGraphHost() : null;
  counts.graph = graphHost ? buildGraphPanel(graphHost, map.nodes, map.edges) : null;
  if (trace) ui.buildTracePanel(trace);
  let follow = false;
  const ctl = ui.buildControls();
  const findTop = (id) => {
    const c = world.tops.get(Number(id));
    if (!c) return false;
    setFollow(false);
    const d = Math.max(20, rodLength * 25);
    camera.position.set(c.x - 0.3 * d, c.y - d, c.z + 0.8 * d);
    controls.target.copy(c);
    controls.update();
    return true;
  };
  counts.legend_tops = ui.buildLegend(scene, esdf.dMax, findTop, !!trace);
  const traceLayers = trace ? {
    trace: { label: `simulation trace (run ${trace.run})`, objects: [traced.group] },
    sim: { label: 'simulated robot', objects: [simBody.group] },
  } : {};
  ui.buildLayerSwitches({
    obstacles: { label: 'obstacles', objects: [world.obstacles] },
    surfaces: { label: 'rollable surfaces', objects: [world.surfaces] },
    roadmap: { label: 'roadmap', objects: [map.group] },
    roadmap_guide: { label: 'roadmap guide (before shortening)', objects: [map.rawGuide] },
    region: { label: 'roadmap query region', objects: [map.region] },
    graph: { label: 'connectivity graph', objects: [graphHost] },
    flight: { label: 'flight B-spline', objects: [flights.curves] },
    control: { label: 'control points', objects: [flights.controls] },
    esdf: { label: `ESDF slice (z ${scene.esdf.z.toFixed(1)} m)`, objects: [esdf.group], on: !plan },
    footprints: { label: 'footprints', objects: [feet.group] },
    robot: { label: 'robot', objects: [body.group] },
    ...traceLayers,
  }, layerOverrides(opts));

  const start = scene.start.pose
    ? { center: new THREE.Vector3(...scene.start.pose.center),
      rotation: new THREE.Quaternion(scene.start.pose.rotation[1], scene.start.pose.rotation[2],
        scene.start.pose.rotation[3], scene.start.pose.rotation[0]) }
    : null;
  const timeline = buildTimeline(plan, nodesBody, robot.roll_s || 1, start);
  // The clock runs to the later of the plan's end and the trace's last measured pose.
  const end = Math.max(timeline.end, traced.poses.length ? traced.poses.at(-1).t : -Infinity);
  let t = opts.t !== undefined ? Number(opts.t) : timeline.start;
  let playing = !opts.paused;
  ctl.speed.value = opts.speed || ctl.speed.value;
  const span = Math.max(end - timeline.start, 1e-9);
  // Following: the camera keeps its offset from the robot's centre (orbiting still works around it).
  const followed = new THREE.Vector3();
  function setFollow(on) {
    follow = on;
    ctl.follow.checked = on;
    const pose = timeline.poseAt(t) || tracePoseAt(traced.poses, t);
    if (!on || !pose) return;
    if (big) {
      const d = Math.max(12, rodLength * 15);
      camera.position.copy(pose.center).add(new THREE.Vector3(-0.3 * d, -d, 0.7 * d));
    } else {
      camera.position.add(pose.center.clone().sub(controls.target));
    }
    controls.target.copy(pose.center);
    followed.copy(pose.center);
    controls.update();
  }
  ctl.follow.onchange = () => setFollow(ctl.follow.checked);
  setFollow(!!opts.follow || (big && !opts.nofollow && !opts.camera && (plan || trace) !== null));
  const setPlaying = (p) => {
    playing = p;
    ctl.play.textContent = p ? '❚❚ pause' : '▶ play';
  };
  setPlaying(playing);
  ctl.play.onclick = () => setPlaying(!playing);
  ctl.slider.oninput = () => {
    t = timeline.start + (Number(ctl.slider.value) / 1000) * span;
    setPlaying(false);
  };

  const report = { ready: false, errors, counts, frames: 0, t: 0, t_first: null, webgl: renderer.capabilities.isWebGL2 ? 2 : 1,
    duration_s: end, pieces: timeline.pieces.length, big, interactive_ms: null,
    trace: trace ? { run: trace.run, runs: trace.runs, verdict: trace.verdict, legs: trace.legs.map((l) => l.verdict) } : null };
  // #find=ID: start over that top, as the legend's search does.
  if (opts.find !== undefined) report.found = findTop(opts.find) ? Number(opts.find) : null;
  let last = performance.now();
  function frame(now) {
    const dt = Math.min(Math.max((now - last) / 1000, 0), 0.1);
    last = now;
    if (report.t_first === null) report.t_first = t;
    if (playing) {
      t += dt * Number(ctl.speed.value);
      if (t > end + 1) t = timeline.start;
    }
    const pose = timeline.poseAt(t);
    body.update(pose);
    const simPose = simBody ? tracePoseAt(traced.poses, t) : null;
    if (simBody) simBody.update(simPose);
    const lead = pose || simPose;
    if (follow && lead) {
      const d = lead.center.clone().sub(followed);
      camera.position.add(d);
      controls.target.add(d);
      followed.copy(lead.center);
    }
    const piece = timeline.pieceAt(t);
    ctl.slider.value = String(Math.round(((Math.min(t, end) - timeline.start) / span) * 1000));
    ctl.time.textContent = `t ${Math.min(t, end).toFixed(2)} / ${end.toFixed(2)} s${piece ? ` · ${piece.kind}` : ''}`;
    controls.update();
    renderer.render(root, camera);
    report.frames += 1;
    report.t = t;
    if (!report.ready) report.interactive_ms = Math.round(performance.now());
    report.ready = true;
    report.following = follow;
    // Every early frame is reported: a slow renderer may draw only a few (the end-to-end test reads them).
    if (report.frames <= 30 || report.frames % 10 === 1 || !playing) status.textContent = JSON.stringify(report);
    requestAnimationFrame(frame);
  }
  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
  });
  window.tensegrone = { report, timeline, setTime: (x) => (t = x), setPlaying, setFollow, findTop };
  status.textContent = JSON.stringify(report);
  requestAnimationFrame(frame);
}

try {
  run();
} catch (e) {
  errors.push(String(e && e.stack ? e.stack : e));
  ui.showError(`The viewer failed: ${e}`);
  const s = document.getElementById('tg-status') || ui.statusElement();
  s.textContent = JSON.stringify({ ready: false, errors });
}

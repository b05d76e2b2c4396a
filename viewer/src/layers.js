// Builders of the scene's layers: each returns a three.js Group and the number of things it drew.
import * as THREE from 'three';
import { COLOURS, esdfColour, labelColour, labelId } from './colours.js';
import { bsplinePoint } from './timeline.js';

const v3 = (p) => new THREE.Vector3(p[0], p[1], p[2]);

function material(colour, extra = {}) {
  return new THREE.MeshStandardMaterial({ color: colour, roughness: 0.8, metalness: 0.0, ...extra });
}

function roadmapNodes(roadmap) {
  const out = [];
  const add = (list, kind) =>
    (list || []).forEach((n) => out.push({
      p: v3(n.position || n.p),
      label: labelId(n.label !== undefined ? n.label : n.on),
      bridge: (n.kind || kind) === 'bridge',
    }));
  add(roadmap.nodes, 'guard');
  add(roadmap.guards, 'guard');
  add(roadmap.bridges, 'bridge');
  return out;
}

/// Edges as [a, b], each with the polyline it follows when the file gives one (docs/roadmap.md).
function roadmapEdges(roadmap) {
  return (roadmap.edges || []).map((e) => {
    const ab = Array.isArray(e) ? [e[0], e[1]] : [e.a, e.b];
    ab.polyline = !Array.isArray(e) && Array.isArray(e.polyline) && e.polyline.length >= 2 ? e.polyline.map(v3) : null;
    return ab;
  });
}

/// Guards (spheres) and bridges (octahedra) coloured by label, edges coloured by the kind of link
/// (Fig. 9a-c), and the guide paths.
export function buildRoadmap(roadmap, radius, groundZ = 0) {
  const group = new THREE.Group();
  if (!roadmap) {
    return { group, rawGuide: new THREE.Group(), region: new THREE.Group(), nodes: [], edges: [],
      counts: { guards: 0, bridges: 0, edges: 0, guide_paths: 0, guide_points: 0, guide_roadmap_points: 0, region_points: 0 } };
  }
  const nodes = roadmapNodes(roadmap);
  const edges = roadmapEdges(roadmap);
  // One instanced mesh per kind, coloured per instance: thousands of nodes stay a few draw calls.
  const sphere = new THREE.SphereGeometry(radius, 16, 10);
  const octa = new THREE.OctahedronGeometry(radius * 1.5);
  const guardList = nodes.filter((n) => !n.bridge);
  const bridgeList = nodes.filter((n) => n.bridge);
  const m4 = new THREE.Matrix4();
  const colour = new THREE.Color();
  const nodeMesh = (geom, list, extra) => {
    const mesh = new THREE.InstancedMesh(geom, material('#ffffff', extra), Math.max(list.length, 1));
    list.forEach((n, i) => {
      mesh.setMatrixAt(i, m4.makeTranslation(n.p.x, n.p.y, n.p.z));
      mesh.setColorAt(i, colour.set(labelColour(n.label)));
    });
    mesh.count = list.length;
    mesh.computeBoundingSphere();
    group.add(mesh);
  };
  nodeMesh(sphere, guardList, {});
  nodeMesh(octa, bridgeList, { emissive: '#333333', flatShading: true });
  // The bridges' white outlines, merged into one line set.
  const edgeOf = new THREE.EdgesGeometry(octa).attributes.position.array;
  const rings = new Float32Array(edgeOf.length * bridgeList.length);
  bridgeList.forEach((n, i) => {
    for (let k = 0; k < edgeOf.length; k += 3) {
      rings[i * edgeOf.length + k] = edgeOf[k] + n.p.x;
      rings[i * edgeOf.length + k + 1] = edgeOf[k + 1] + n.p.y;
      rings[i * edgeOf.length + k + 2] = edgeOf[k + 2] + n.p.z;
    }
  });
  const ringGeom = new THREE.BufferGeometry();
  ringGeom.setAttribute('position', new THREE.BufferAttribute(rings, 3));
  group.add(new THREE.LineSegments(ringGeom, new THREE.LineBasicMaterial({ color: 0xffffff })));
  const guards = guardList.length;
  const bridges = bridgeList.length;
  const pos = [];
  const col = [];
  const c = new THREE.Color();
  edges.forEach((e) => {
    const na = nodes[e[0]];
    const nb = nodes[e[1]];
    if (!na || !nb) return;
    c.set(na.label === nb.label ? labelColour(na.label) : '#ff9f1c');
    const pts = e.polyline || [na.p, nb.p];
    for (let i = 1; i < pts.length; ++i) {
      pos.push(pts[i - 1].x, pts[i - 1].y, pts[i - 1].z, pts[i].x, pts[i].y, pts[i].z);
      col.push(c.r, c.g, c.b, c.r, c.g, c.b);
    }
  });
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
  g.setAttribute('color', new THREE.Float32BufferAttribute(col, 3));
  group.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.7 })));
  const paths = roadmap.guide_paths || [];
  const guide = guideLines(paths[0]);
  if (guide.shortened.length >= 2) {
    const curve = new THREE.CurvePath();
    const pts = guide.shortened;
    for (let i = 1; i < pts.length; ++i) curve.add(new THREE.LineCurve3(pts[i - 1], pts[i]));
    group.add(new THREE.Mesh(new THREE.TubeGeometry(curve, pts.length * 8, radius * 0.35, 6, false),
      material(COLOURS.guide, { transparent: true, opacity: 0.8 })));
  }
  // The roadmap's own guide beside it, dashed (its own layer): what the shortening removed.
  const rawGroup = new THREE.Group();
  if (guide.roadmap.length >= 2) {
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(guide.roadmap),
      new THREE.LineDashedMaterial({ color: COLOURS.roadmapGuide, dashSize: radius * 2, gapSize: radius }));
    line.computeLineDistances();
    rawGroup.add(line);
  }
  const region = regionOutline(roadmap.region, groundZ);
  return { group, rawGuide: rawGroup, region: region.group, nodes, edges, counts: { guards, bridges, edges: edges.length,
    guide_paths: paths.length, guide_points: guide.shortened.length, guide_roadmap_points: guide.roadmap.length,
    region_points: region.points } };
}

/// The query region the roadmap sampled (docs/roadmap.md, Query region): a corridor round the
/// segment from start to goal (or an older file's ellipse with foci at start and goal) drawn on the
/// ground as a closed line of 96 points; nothing for the whole world.
const REGION_POINTS = 96;
function regionOutline(region, z) {
  const group = new THREE.Group();
  const ends = region && (region.shape === 'corridor' ? region.ends : region.foci);
  if (!region || !['corridor', 'ellipse'].includes(region.shape) || !Array.isArray(ends) || ends.length !== 2) {
    return { group, points: 0 };
  }
  const [f1, f2] = ends;
  const cx = (f1[0] + f2[0]) / 2;
  const cy = (f1[1] + f2[1]) / 2;
  const len = Math.hypot(f2[0] - f1[0], f2[1] - f1[1]);
  const ux = len > 0 ? (f2[0] - f1[0]) / len : 1;
  const uy = len > 0 ? (f2[1] - f1[1]) / len : 0;
  const pts = [];
  for (let i = 0; i < REGION_POINTS; ++i) {
    const t = (2 * Math.PI * i) / REGION_POINTS;
    let a;
    let b;
    if (region.shape === 'corridor') {
      // Half a circle round each end, joined by the two sides.
      const w = region.half_width;
      a = w * Math.cos(t) + (Math.cos(t) >= 0 ? len / 2 : -len / 2);
      b = w * Math.sin(t);
    } else {
      a = region.semi_major * Math.cos(t);
      b = region.semi_minor * Math.sin(t);
    }
    pts.push(new THREE.Vector3(cx + a * ux - b * uy, cy + a * uy + b * ux, z));
  }
  group.add(new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(pts),
    new THREE.LineBasicMaterial({ color: COLOURS.region })));
  return { group, points: pts.length };
}

/// The cheapest guide path's legs joined, twice: as pulled tight (`polyline`) and as the roadmap
/// found it (`roadmap_polyline`, docs/roadmap.md; a leg without one was not shortened). Repeated
/// points (one leg's last is the next one's first) are kept once; `roadmap` is empty when the
/// shortening changed nothing.
function guideLines(gp) {
  const join = (key) => {
    const out = [];
    ((gp && gp.legs) || []).forEach((leg) => {
      const pts = Array.isArray(leg[key]) && leg[key].length ? leg[key] : leg.polyline || [];
      pts.forEach((p) => {
        const q = v3(p);
        if (!out.length || out.at(-1).distanceTo(q) > 1e-9) out.push(q);
      });
    });
    return out;
  };
  const shortened = join('polyline');
  const roadmap = join('roadmap_polyline');
  const same = roadmap.length === shortened.length && roadmap.every((p, i) => p.distanceTo(shortened[i]) <= 1e-9);
  return { shortened, roadmap: same ? [] : roadmap };
}

/// The flight B-splines (curve, control polygon, control points) of every fly segment (Fig. 10).
export function buildFlights(plan, radius) {
  const curves = new THREE.Group();
  const controls = new THREE.Group();
  let samples = 0;
  let points = 0;
  let flights = 0;
  const segments = plan && plan.segments ? plan.segments : [];
  segments.filter((s) => s.mode === 'fly').forEach((s) => {
    ++flights;
    samples += (s.samples || []).length;
    const bs = s.bspline || {};
    const cps = bs.control_points || [];
    points += cps.length;
    let pts = [];
    if (cps.length > bs.degree) {
      const tEnd = (cps.length - bs.degree) * bs.knot_interval_s;
      const n = Math.max(64, cps.length * 12);
      for (let i = 0; i <= n; ++i) pts.push(bsplinePoint(cps, bs.degree, bs.knot_interval_s, (tEnd * i) / n));
    } else {
      pts = (s.samples || []).map((x) => v3(x.p));
    }
    if (pts.length >= 2) {
      const curve = new THREE.CatmullRomCurve3(pts, false, 'centripetal');
      curves.add(new THREE.Mesh(new THREE.TubeGeometry(curve, pts.length * 2, radius * 0.3, 8, false),
        material(COLOURS.flight, { emissive: COLOURS.flight, emissiveIntensity: 0.3 })));
    }
    const cube = new THREE.BoxGeometry(radius * 1.2, radius * 1.2, radius * 1.2);
    const cmat = material(COLOURS.control);
    cps.forEach((q) => {
      const m = new THREE.Mesh(cube, cmat);
      m.position.copy(v3(q));
      controls.add(m);
    });
    const poly = new THREE.BufferGeometry().setFromPoints(cps.map(v3));
    const line = new THREE.Line(poly, new THREE.LineDashedMaterial({ color: COLOURS.control, dashSize: radius * 2,
      gapSize: radius * 1.5 }));
    line.computeLineDistances();
    controls.add(line);
  });
  return { curves, controls, counts: { flights, flight_samples: samples, control_points: points } };
}

/// The ESDF slice as a coloured, see-through plane at its height (Fig. 10a).
export function buildEsdf(esdf) {
  const group = new THREE.Group();
  if (!esdf || !esdf.nx || !esdf.ny) return { group, dMax: 0 };
  const dMax = Math.max(0.5, ...esdf.distance.slice(0, 200000).filter((d) => Number.isFinite(d))) || 1;
  const data = new Uint8Array(esdf.nx * esdf.ny * 4);
  esdf.distance.forEach((d, i) => {
    const [r, g, b] = esdfColour(Number.isFinite(d) ? d : dMax, dMax);
    data.set([r, g, b, 255], i * 4);
  });
  const tex = new THREE.DataTexture(data, esdf.nx, esdf.ny, THREE.RGBAFormat);
  tex.magFilter = THREE.NearestFilter;
  tex.colorSpace = THREE.SRGBColorSpace;
  tex.needsUpdate = true;
  const w = esdf.nx * esdf.resolution;
  const h = esdf.ny * esdf.resolution;
  const plane = new THREE.Mesh(new THREE.PlaneGeometry(w, h),
    new THREE.MeshBasicMaterial({ map: tex, transparent: true, opacity: 0.55, side: THREE.DoubleSide,
      depthWrite: false }));
  plane.position.set(esdf.origin[0] + w / 2, esdf.origin[1] + h / 2, esdf.z);
  group.add(plane);
  return { group, dMax };
}

/// Contact triangles of every roll step, takeoff faces red and others blue (Fig. 11-13), and the
/// centre's rolling path.
export function buildFootprints(plan, nodesBody, takeoffFaces) {
  const group = new THREE.Group();
  const isTakeoff = (f) => takeoffFaces.some((t) => [...t].sort((a, b) => a - b).join() === [...f].sort((a, b) => a - b).join());
  let count = 0;
  let steps = 0;
  const segments = plan && plan.segments ? plan.segments : [];
  const mats = {
    true: new THREE.MeshBasicMaterial({ color: COLOURS.takeoff, side: THREE.DoubleSide, transparent: true, opacity: 0.85 }),
    false: new THREE.MeshBasicMaterial({ color: COLOURS.otherFace, side: THREE.DoubleSide, transparent: true, opacity: 0.55 }),
  };
  // Merged: one mesh per kind and one outline set, however many steps a plan has.
  const tris = { true: [], false: [] };
  const loops = [];
  const lift = new THREE.Vector3(0, 0, 0.006);
  segments.filter((s) => s.mode === 'roll').forEach((s) => {
    const path = [];
    s.steps.forEach((st) => {
      ++steps;
      const q = new THREE.Quaternion(st.rotation[1], st.rotation[2], st.rotation[3], st.rotation[0]);
      const c = v3(st.center);
      const pts = st.face.map((n) => v3(nodesBody[n]).applyQuaternion(q).add(c).add(lift));
      pts.forEach((p) => tris[isTakeoff(st.face)].push(p.x, p.y, p.z));
      [0, 1, 1, 2, 2, 0].forEach((k) => loops.push(pts[k].x, pts[k].y, pts[k].z));
      path.push(new THREE.Vector3(c.x, c.y, pts[0].z + 0.004));
      ++count;
    });
    if (path.length >= 2)
      group.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(path),
        new THREE.LineBasicMaterial({ color: 0x333333 })));
  });
  const geometry = (list) => {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(list, 3));
    return g;
  };
  [true, false].forEach((k) => tris[k].length && group.add(new THREE.Mesh(geometry(tris[k]), mats[k])));
  if (loops.length)
    group.add(new THREE.LineSegments(geometry(loops), new THREE.LineBasicMaterial({ color: 0x1a1a1a, transparent: true,
      opacity: 0.6 })));
  return { group, counts: { footprints: count, roll_steps: steps } };
}

/// The six-bar robot: rods as cylinders, cables as lines, nodes as small spheres; update(pose) moves it.
/// `look` = {rod, cable, opacity} draws another body (the simulated one) apart from the planned one.
export function buildRobot(robot, rodLength, look = {}) {
  const group = new THREE.Group();
  const rodRadius = rodLength * 0.025;
  const rodGeom = new THREE.CylinderGeometry(rodRadius, rodRadius, 1, 12);
  const seeThrough = look.opacity !== undefined ? { transparent: true, opacity: look.opacity } : {};
  const rodMat = material(look.rod || COLOURS.rod, { roughness: 0.5, ...seeThrough });
  const rods = robot.rods.map(() => {
    const m = new THREE.Mesh(rodGeom, rodMat);
    group.add(m);
    return m;
  });
  const nodeGeom = new THREE.SphereGeometry(rodRadius * 1.6, 10, 8);
  const nodeMat = material('#333333');
  const nodes = robot.nodes_body.map(() => {
    const m = new THREE.Mesh(nodeGeom, nodeMat);
    group.add(m);
    return m;
  });
  const cableGeom = new THREE.BufferGeometry();
  const cablePos = new Float32Array(robot.cables.length * 6);
  cableGeom.setAttribute('position', new THREE.BufferAttribute(cablePos, 3));
  const cables = new THREE.LineSegments(cableGeom, new THREE.LineBasicMaterial({ color: look.cable || COLOURS.cable, ...seeThrough }));
  cables.frustumCulled = false;
  group.add(cables);
  const up = new THREE.Vector3(0, 1, 0);
  const world = robot.nodes_body.map(() => new THREE.Vector3());
  function update(pose) {
    group.visible = !!pose;
    if (!pose) return;
    robot.nodes_body.forEach((n, i) => world[i].set(n[0], n[1], n[2]).applyQuaternion(pose.rotation).add(pose.center));
    world.forEach((p, i) => nodes[i].position.copy(p));
    robot.rods.forEach(([a, b], i) => {
      const d = world[b].clone().sub(world[a]);
      rods[i].position.copy(world[a]).addScaledVector(d, 0.5);
      rods[i].scale.set(1, d.length(), 1);
      rods[i].quaternion.setFromUnitVectors(up, d.normalize());
    });
    robot.cables.forEach(([a, b], i) => {
      cablePos.set([world[a].x, world[a].y, world[a].z, world[b].x, world[b].y, world[b].z], i * 6);
    });
    cableGeom.attributes.position.needsUpdate = true;
  }
  return { group, update, counts: { rods: rods.length, cables: robot.cables.length }, world };
}

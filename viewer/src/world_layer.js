// The world's layers at any scale (docs/viewer.md, Big worlds): boxes, cylinders and spheres as one
// THREE.InstancedMesh per shape (a 50,000-obstacle city is a handful of draw calls), prisms as meshes,
// the rollable tops as instanced caps coloured by label, and box outlines merged into one line set.
import * as THREE from 'three';
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js';
import { COLOURS, labelColour } from './colours.js';
import { instanced } from './instancing.js';
import { buildMap } from './map_layer.js';

/// Outlines cost 24 vertices per box: drawn up to this many obstacles.
const MAX_OUTLINED = 5000;

function material(colour, extra = {}) {
  return new THREE.MeshStandardMaterial({ color: colour, roughness: 0.8, metalness: 0.0, ...extra });
}

/// Polygon k of the compact prism arrays, as [[x, y], ...].
function prismPolygon(pr, k) {
  const out = [];
  for (let c = pr.start[k]; c < pr.start[k + 1]; ++c) out.push([pr.xy[2 * c], pr.xy[2 * c + 1]]);
  return out;
}

/// Prisms merged into one geometry (each extruded, then joined): one draw call for thousands.
function prismMesh(pr, mat) {
  const parts = pr.index.map((_, k) => {
    const g = new THREE.ExtrudeGeometry(prismShape(prismPolygon(pr, k)), { depth: pr.z[2 * k + 1] - pr.z[2 * k],
      bevelEnabled: false });
    g.translate(0, 0, pr.z[2 * k]);
    g.clearGroups();
    return g.deleteAttribute('uv');
  });
  return parts.length ? new THREE.Mesh(mergeGeometries(parts), mat) : null;
}

/// The prisms' rollable caps merged, coloured per vertex by label; records each cap's centre.
function prismCaps(pr, lift, centres) {
  const parts = [];
  const c = new THREE.Color();
  pr.index.forEach((_, k) => {
    const s = pr.surface[k];
    if (s === null || s === undefined) return;
    const poly = prismPolygon(pr, k);
    const g = new THREE.ShapeGeometry(prismShape(poly)).toNonIndexed();
    g.translate(0, 0, pr.z[2 * k + 1] + lift);
    g.deleteAttribute('uv');
    c.set(labelColour(s));
    const n = g.attributes.position.count;
    g.setAttribute('color', new THREE.Float32BufferAttribute(new Array(n).fill(0).flatMap(() => [c.r, c.g, c.b]), 3));
    parts.push(g);
    const m = poly.reduce((a, q) => [a[0] + q[0] / poly.length, a[1] + q[1] / poly.length], [0, 0]);
    if (!centres.has(s)) centres.set(s, []);
    centres.get(s).push(new THREE.Vector3(m[0], m[1], pr.z[2 * k + 1]));
  });
  if (!parts.length) return { mesh: null, n: 0 };
  const mat = capMaterial();
  mat.vertexColors = true;
  return { mesh: new THREE.Mesh(mergeGeometries(parts), mat), n: parts.length };
}

function prismShape(polygon) {
  const shape = new THREE.Shape();
  polygon.forEach((p, i) => (i ? shape.lineTo(p[0], p[1]) : shape.moveTo(p[0], p[1])));
  shape.closePath();
  return shape;
}

const Z = new THREE.Vector3(0, 0, 1);
function compose(m, x, y, z, sx, sy, sz, yawDeg = 0) {
  const q = new THREE.Quaternion().setFromAxisAngle(Z, THREE.MathUtils.degToRad(yawDeg));
  return m.compose(new THREE.Vector3(x, y, z), q, new THREE.Vector3(sx, sy, sz));
}

function boxOutlines(boxes) {
  const n = boxes.index.length;
  const pos = new Float32Array(n * 72);
  const corner = [];
  const m = new THREE.Matrix4();
  const v = new THREE.Vector3();
  for (let i = 0; i < n; ++i) {
    const c = boxes.center.slice(3 * i, 3 * i + 3);
    const s = boxes.size.slice(3 * i, 3 * i + 3);
    compose(m, c[0], c[1], c[2], s[0], s[1], s[2], boxes.yaw_deg[i]);
    corner.length = 0;
    for (let k = 0; k < 8; ++k) corner.push(v.set(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5).applyMatrix4(m).toArray());
    let o = i * 72;
    for (let a = 0; a < 8; ++a)
      for (const bit of [1, 2, 4]) {
        if (a & bit) continue;
        pos.set(corner[a], o);
        pos.set(corner[a | bit], o + 3);
        o += 6;
      }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: 0x555555, transparent: true, opacity: 0.6 }));
}

function groundAndBounds(scene, obstacles, size) {
  const b = scene.bounds;
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(size[0], size[1]),
    material(scene.ground_rollable ? '#dfe8f5' : '#e6e6e6', { side: THREE.DoubleSide }));
  ground.position.set(b.min[0] + size[0] / 2, b.min[1] + size[1] / 2, b.min[2] - 0.002);
  obstacles.add(ground);
  const bounds = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.BoxGeometry(size[0], size[1], size[2])),
    new THREE.LineBasicMaterial({ color: COLOURS.bounds, transparent: true, opacity: 0.5 }));
  bounds.position.set(b.min[0] + size[0] / 2, b.min[1] + size[1] / 2, b.min[2] + size[2] / 2);
  obstacles.add(bounds);
}

function groundGrid(scene, size) {
  const b = scene.bounds;
  const step = Math.pow(10, Math.floor(Math.log10(Math.max(size[0], size[1]) / 4)));
  const pts = [];
  for (let x = Math.ceil(b.min[0] / step) * step; x <= b.max[0] + 1e-9; x += step)
    pts.push(x, b.min[1], b.min[2], x, b.max[1], b.min[2]);
  for (let y = Math.ceil(b.min[1] / step) * step; y <= b.max[1] + 1e-9; y += step)
    pts.push(b.min[0], y, b.min[2], b.max[0], y, b.min[2]);
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(pts, 3));
  return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: labelColour('ground'), transparent: true, opacity: 0.35 }));
}

const capMaterial = () => new THREE.MeshBasicMaterial({ side: THREE.DoubleSide, polygonOffset: true,
  polygonOffsetFactor: -2, polygonOffsetUnits: -2 });

/// Instanced caps on the rollable tops of one shape; records each top's centre in `centres`.
function caps(list, geometry, placeTop, centres) {
  const which = [];
  list.surface.forEach((s, i) => s !== null && s !== undefined && which.push(i));
  const mesh = instanced(geometry, capMaterial(), which.length, (k, m) => placeTop(which[k], m));
  const c = new THREE.Color();
  const p = new THREE.Vector3();
  const m = new THREE.Matrix4();
  which.forEach((i, k) => {
    mesh.setColorAt(k, c.set(labelColour(list.surface[i])));
    mesh.getMatrixAt(k, m);
    const id = list.surface[i];
    if (!centres.has(id)) centres.set(id, []);
    centres.get(id).push(p.setFromMatrixPosition(m).clone());
  });
  if (mesh.instanceColor) mesh.instanceColor.needsUpdate = true;
  return { mesh, n: which.length };
}

/// Obstacles (grey) and, apart, the rollable surfaces coloured by label; `tops` maps a top's label to
/// the centre of its caps (for the legend's search).
export function buildWorld(scene) {
  const obstacles = new THREE.Group();
  const surfaces = new THREE.Group();
  const b = scene.bounds;
  const size = [b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]];
  const mat = material(COLOURS.obstacle, { transparent: true, opacity: 0.92 });
  const o = scene.obstacles;
  const bx = o.boxes;
  const cy = o.cylinders;
  const sp = o.spheres;
  const nb = bx.index.length;
  const nc = cy.index.length;
  const boxAt = (i, m) => compose(m, bx.center[3 * i], bx.center[3 * i + 1], bx.center[3 * i + 2],
    bx.size[3 * i], bx.size[3 * i + 1], bx.size[3 * i + 2], bx.yaw_deg[i]);
  const cylAt = (i, m) => compose(m, cy.center[2 * i], cy.center[2 * i + 1], (cy.z[2 * i] + cy.z[2 * i + 1]) / 2,
    cy.radius[i], cy.radius[i], cy.z[2 * i + 1] - cy.z[2 * i]);
  const cylGeom = new THREE.CylinderGeometry(1, 1, 1, 32).rotateX(Math.PI / 2); // three's stand on y; ours on z
  obstacles.add(instanced(new THREE.BoxGeometry(1, 1, 1), mat, nb, boxAt));
  obstacles.add(instanced(cylGeom, mat, nc, cylAt));
  obstacles.add(instanced(new THREE.SphereGeometry(1, 24, 12), mat, sp.index.length, (i, m) =>
    compose(m, sp.center[3 * i], sp.center[3 * i + 1], sp.center[3 * i + 2], sp.radius[i], sp.radius[i], sp.radius[i])));
  const prisms = prismMesh(o.prisms, mat);
  if (prisms) obstacles.add(prisms);
  if (o.count <= MAX_OUTLINED && nb) obstacles.add(boxOutlines(bx));
  groundAndBounds(scene, obstacles, size);

  if (scene.ground_rollable) surfaces.add(groundGrid(scene, size));
  const centres = new Map();
  const lift = 0.004;
  const boxCaps = caps(bx, new THREE.PlaneGeometry(1, 1), (i, m) => compose(m, bx.center[3 * i], bx.center[3 * i + 1],
    bx.center[3 * i + 2] + bx.size[3 * i + 2] / 2 + lift, bx.size[3 * i], bx.size[3 * i + 1], 1, bx.yaw_deg[i]), centres);
  const cylCaps = caps(cy, new THREE.CircleGeometry(1, 32), (i, m) => compose(m, cy.center[2 * i], cy.center[2 * i + 1],
    cy.z[2 * i + 1] + lift, cy.radius[i], cy.radius[i], 1), centres);
  surfaces.add(boxCaps.mesh, cylCaps.mesh);
  let tops = boxCaps.n + cylCaps.n;
  const prismTops = prismCaps(o.prisms, lift, centres);
  if (prismTops.mesh) surfaces.add(prismTops.mesh);
  tops += prismTops.n;
  const topCentres = new Map();
  centres.forEach((list, id) => topCentres.set(id, list.reduce((a, q) => a.add(q), new THREE.Vector3()).divideScalar(list.length)));
  let mapCounts = {};
  if (scene.map) {
    const m = buildMap(scene.map, obstacles, surfaces);
    m.tops.forEach((c, id) => topCentres.set(id, c));
    tops += m.tops.size;
    mapCounts = m.counts;
  }
  return { obstacles, surfaces, tops: topCentres,
    counts: { obstacles: o.count, tops, ...mapCounts, draw_calls: obstacles.children.length + surfaces.children.length } };
}

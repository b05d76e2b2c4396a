// A map world's layers (docs/viewer.md, Maps): the occupied cells as instanced boxes, one per run of
// cells along x (points, one per cell, beyond MAX_MAP_BOXES runs), and the surfaces found in the
// map as instanced squares, one per run of columns, coloured by label.
import * as THREE from 'three';
import { COLOURS, labelColour } from './colours.js';
import { instanced } from './instancing.js';

/// Runs drawn as boxes up to this many; beyond, every cell is a point (a big map stays one draw call).
export const MAX_MAP_BOXES = 200000;

const NO_ROTATION = new THREE.Quaternion();

/// The map's cells into `obstacles` and its surfaces into `surfaces`; returns counts and each top's
/// centre (for the legend's search).
export function buildMap(map, obstacles, surfaces) {
  const r = map.resolution;
  const o = map.origin;
  const runs = map.runs;
  const n = runs.length / 4;
  const p = new THREE.Vector3();
  const s = new THREE.Vector3();
  const counts = { map_cells: map.cells, map_boxes: 0, map_points: 0, map_surface_runs: 0 };
  if (n <= MAX_MAP_BOXES) {
    const mat = new THREE.MeshStandardMaterial({ color: COLOURS.mapCell, roughness: 0.9, metalness: 0.0 });
    obstacles.add(instanced(new THREE.BoxGeometry(1, 1, 1), mat, n, (q, m) => {
      const [i, j, k, len] = runs.slice(4 * q, 4 * q + 4);
      const z0 = o[2] + k * r;
      const z1 = Math.max(map.top[q], z0 + 1e-3);
      p.set(o[0] + (i + len / 2) * r, o[1] + (j + 0.5) * r, (z0 + z1) / 2);
      m.compose(p, NO_ROTATION, s.set(len * r, r, z1 - z0));
    }));
    counts.map_boxes = n;
  } else {
    const pos = new Float32Array(3 * map.cells);
    let c = 0;
    for (let q = 0; q < n; ++q) {
      const [i, j, k, len] = runs.slice(4 * q, 4 * q + 4);
      for (let a = 0; a < len; ++a, ++c)
        pos.set([o[0] + (i + a + 0.5) * r, o[1] + (j + 0.5) * r, o[2] + (k + 0.5) * r], 3 * c);
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    obstacles.add(new THREE.Points(g, new THREE.PointsMaterial({ color: COLOURS.mapCell, size: r, sizeAttenuation: true })));
    counts.map_points = c;
  }
  // Surfaces: squares just above each run of columns, at the surface's height.
  const sf = map.surfaces;
  const cols = sf.columns;
  const nr = cols.length / 3;
  const colour = new THREE.Color();
  const centres = new Map();
  const mat = new THREE.MeshBasicMaterial({ side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: -2,
    polygonOffsetUnits: -2 });
  const surfaceOf = new Int32Array(nr);
  for (let k = 0; k < sf.id.length; ++k) surfaceOf.fill(k, sf.start[k], sf.start[k + 1]);
  const lift = 0.004;
  const mesh = instanced(new THREE.PlaneGeometry(1, 1), mat, nr, (q, m) => {
    const [i, j, len] = cols.slice(3 * q, 3 * q + 3);
    p.set(o[0] + (i + len / 2) * r, o[1] + (j + 0.5) * r, sf.height[surfaceOf[q]] + lift);
    m.compose(p, NO_ROTATION, s.set(len * r, r, 1));
  });
  for (let q = 0; q < nr; ++q) {
    const id = sf.id[surfaceOf[q]];
    mesh.setColorAt(q, colour.set(labelColour(id)));
    if (id === 'ground') continue;
    const [i, j, len] = cols.slice(3 * q, 3 * q + 3);
    if (!centres.has(id)) centres.set(id, { sum: new THREE.Vector3(), n: 0 });
    const e = centres.get(id);
    e.sum.add(new THREE.Vector3(o[0] + (i + len / 2) * r, o[1] + (j + 0.5) * r, sf.height[surfaceOf[q]]).multiplyScalar(len));
    e.n += len;
  }
  if (mesh.instanceColor) mesh.instanceColor.needsUpdate = true;
  surfaces.add(mesh);
  counts.map_surface_runs = nr;
  const tops = new Map();
  centres.forEach((e, id) => tops.set(id, e.sum.divideScalar(e.n)));
  return { counts, tops };
}

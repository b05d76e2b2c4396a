// One InstancedMesh for many copies of a shape (docs/viewer.md, Big worlds): a draw call for them all.
import * as THREE from 'three';

/// Instanced mesh of `n` copies of `geometry`, `place(i, matrix)` setting each one's transform.
export function instanced(geometry, mat, n, place) {
  const mesh = new THREE.InstancedMesh(geometry, mat, Math.max(n, 1));
  const m = new THREE.Matrix4();
  for (let i = 0; i < n; ++i) {
    place(i, m);
    mesh.setMatrixAt(i, m);
  }
  mesh.count = n;
  mesh.computeBoundingSphere();
  return mesh;
}

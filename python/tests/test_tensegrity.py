"""The tensegrity model: shapes and dtypes, and geometric facts checked independently."""
import numpy as np
import pytest

import tensegrone


@pytest.fixture(scope="module")
def body():
    return tensegrone.Tensegrity()


def test_shapes(body):
    assert body.nodes_body.shape == (12, 3) and body.nodes_body.dtype == np.float64
    assert body.faces.shape == (20, 3) and body.faces.dtype == np.int32
    assert body.rods.shape == (6, 2) and body.cables.shape == (24, 2)
    assert body.closed.sum() == 8  # 8 closed triangles, 12 open ones
    rolls = body.rolls
    assert rolls["from"].shape == (60,) and rolls["edge"].shape == (60, 2)


def test_geometry(body):
    n = body.nodes_body
    assert np.linalg.norm(n[body.rods[:, 1]] - n[body.rods[:, 0]], axis=1) == pytest.approx(0.8)
    assert np.linalg.norm(n[body.cables[:, 1]] - n[body.cables[:, 0]], axis=1) == pytest.approx(body.cable_length)
    assert np.linalg.norm(n, axis=1).max() == pytest.approx(body.bounding_radius)
    # Every face is a hull face: all nodes lie on the inner side of its plane.
    for f, normal in zip(body.faces, body.normals):
        assert ((n - n[f[0]]) @ normal <= 1e-9).all()
    assert body.face_index(body.faces[3][::-1]) == 3 and body.face_index([0, 1, 2]) == -1


def test_resting_pose_and_roll(body):
    face = body.faces[0]
    pose = body.resting_pose(face, [2.0, 3.0], yaw_rad=0.3, height=1.5)
    w = body.world_nodes(pose)
    assert w.shape == (12, 3)
    np.testing.assert_allclose(w[face, 2], 1.5, atol=1e-12)  # the face rests on the surface
    assert (w[:, 2] >= 1.5 - 1e-12).all()
    assert pose.rotation.shape == (4,) and pose.rotation[0] >= 0  # (w, x, y, z)
    assert pose.center[2] == pytest.approx(1.5 + body.centre_heights[0])
    to, edge = body.neighbours(0)[0]
    after = body.roll(pose, to)
    w2 = body.world_nodes(after)
    np.testing.assert_allclose(w2[list(edge)], w[list(edge)], atol=1e-12)  # the shared edge stays
    np.testing.assert_allclose(w2[body.faces[to], 2], 1.5, atol=1e-12)
    with pytest.raises(ValueError):
        body.roll(pose, 0)

"""World queries over numpy arrays against closed-form oracles for a single box."""
import numpy as np
import pytest

import tensegrone
from conftest import one_box_dict

LO, HI = np.array([4.0, 4.0, 0.0]), np.array([6.0, 6.0, 2.0])


def box_sdf(p):
    """Signed distance to the axis-aligned box [LO, HI], in closed form."""
    c, h = (LO + HI) / 2, (HI - LO) / 2
    q = np.abs(p - c) - h
    return np.linalg.norm(np.maximum(q, 0), axis=1) + np.minimum(q.max(axis=1), 0)


@pytest.fixture(scope="module")
def world():
    return tensegrone.World(tensegrone.scenario_from_dict(one_box_dict()))


def test_signed_distance_vectorized(world):
    rng = np.random.default_rng(7)
    p = rng.uniform([0, 0, 0], [10, 10, 5], size=(2000, 3))
    d = world.signed_distance(p)
    assert d.shape == (2000,) and d.dtype == np.float64
    np.testing.assert_allclose(d, box_sdf(p), atol=1e-12)
    assert world.signed_distance([5.0, 5.0, 1.0]) == pytest.approx(-1.0)
    assert world.signed_distance(p.astype(np.float32)).shape == (2000,)  # converted on the way in
    np.testing.assert_array_equal(world.nearest_obstacle(p[:5]), np.zeros(5, np.int32))
    with pytest.raises(ValueError):
        world.signed_distance(np.zeros((4, 2)))


def test_segment_clear(world):
    a = np.array([[1.0, 1, 1], [1, 5, 1], [1, 5, 1], [1, 3.5, 1]])
    b = np.array([[9.0, 1, 1], [9, 5, 1], [1, 9, 1], [9, 3.5, 1]])
    got = world.segment_clear(a, b, clearance=0.25)
    assert got.dtype == np.bool_
    # 3 m, through, 4 m, 0.5 m from the box: clear, blocked, clear, clear of 0.25 but not of 0.75
    np.testing.assert_array_equal(got, [True, False, True, True])
    assert not world.segment_clear(a[3], b[3], clearance=0.75)


def test_surfaces_and_surface_at(world):
    assert world.surfaces[0]["id"] == tensegrone.GROUND
    got = world.surface_at(np.array([[1.0, 1, 0], [1, 1, 1]]))
    np.testing.assert_array_equal(got, [tensegrone.GROUND, tensegrone.AIR])
    assert got.dtype == np.int32


def test_esdf_region(world):
    e = world.esdf([3.0, 3.0, 0.0], [7.0, 7.0, 3.0], 0.25)
    nx, ny, nz = e.dims
    assert (nx, ny, nz) == (16, 16, 12)
    v = e.values
    assert v.shape == (16, 16, 12) and v.dtype == np.float64
    idx = np.stack(np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij"), -1).reshape(-1, 3)
    centres = e.origin + (idx + 0.5) * e.resolution
    exact = box_sdf(centres)
    # Voxel-centre distances: the sign agrees; outside, the nearest occupied centre lies at most
    # half a voxel diagonal inside the box (inside, the region's floor hides the free side below).
    flat = v[idx[:, 0], idx[:, 1], idx[:, 2]]
    assert ((flat < 0) == (exact < 0)).all()
    free = exact > 0
    assert (flat[free] >= exact[free] - 1e-6).all()
    assert (flat[free] - exact[free]).max() <= e.resolution * np.sqrt(3) / 2 + 1e-6
    np.testing.assert_allclose(e.distance(centres), flat, atol=1e-6)

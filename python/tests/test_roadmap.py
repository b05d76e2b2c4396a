"""tensegrone.roadmap() against `tensegrone roadmap`, and its arrays."""
import json

import numpy as np

import tensegrone
from conftest import run_cli


def without_timing(text):
    doc = json.loads(text)
    doc.pop("timing_ms", None)
    return doc


def test_roadmap_equals_the_cli(tmp_path, default_path, default_scenario):
    out = tmp_path / "r.json"
    run_cli("roadmap", default_path, "-o", out, "--seed", 5, "--time-limit", 60)
    r = tensegrone.roadmap(default_scenario, seed=5, time_limit_s=60)
    assert r.stopped_by != "deadline"  # a work budget ended it: reproducible
    assert without_timing(r.to_json(default_scenario.name, 5)) == without_timing(out.read_text())


def test_roadmap_arrays(default_scenario):
    r = tensegrone.roadmap(default_scenario)
    n = len(r.positions)
    assert r.positions.shape == (n, 3) and r.labels.shape == (n,) and r.labels.dtype == np.int32
    assert len(r.guards) + len(r.bridges) == n
    assert r.edges.dtype == np.int32 and r.edges.shape[1] == 2 and (r.edges < n).all()
    assert r.edge_costs.shape == (len(r.edges), 2) and len(r.edge_polylines) == len(r.edges)
    for e, poly in zip(r.edges, r.edge_polylines):
        np.testing.assert_allclose(poly[0], r.positions[e[0]], atol=1e-9)
        np.testing.assert_allclose(poly[-1], r.positions[e[1]], atol=1e-9)
    g = r.guide_paths[0]
    assert g.nodes.dtype == np.int32 and g.nodes[0] == 0 and g.nodes[-1] == 1
    np.testing.assert_allclose(g.legs[0].polyline[0], r.positions[0], atol=1e-9)
    assert [p.cost for p in r.guide_paths] == sorted(p.cost for p in r.guide_paths)

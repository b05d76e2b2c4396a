"""Plans from Python: the CLI's bytes, arrays with the documented shapes, B-splines, JSON, verify,
no plan, the GIL and Ctrl-C."""
import json
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import tensegrone
from conftest import ROOT, one_box_dict, run_cli, strip_timing


def cli_plan(path, out, seed):
    run_cli("plan", path, "-o", out, "--seed", seed, "--time-limit", 60)
    return out.read_text()


@pytest.mark.parametrize("family, seed", [(None, 1), (None, 4), ("city", 1), ("city", 2), ("plateau", 1)])
def test_plan_equals_the_clis_bytes(tmp_path, default_path, family, seed):
    path = default_path
    if family:
        path = tmp_path / "s.yaml"
        run_cli("generate", family, "--seed", seed, "-o", path)
    want = cli_plan(path, tmp_path / "cli.json", seed)
    p = tensegrone.plan(tensegrone.read_scenario(str(path)), seed=seed, time_limit_s=60)
    assert p.stopped_by == "budget" and '"stopped_by": "budget"' in want
    assert strip_timing(p.to_json()) == strip_timing(want)


def test_plan_from_a_dict_equals_the_cli_on_its_yaml(tmp_path, default_dict):
    default_dict["planner"]["seed"] = 2
    s = tensegrone.scenario_from_dict(default_dict)
    path = tmp_path / "d.yaml"
    s.write(str(path))
    p = tensegrone.plan(s, time_limit_s=60)
    assert p.scenario_sha256 == s.sha256
    assert strip_timing(p.to_json()) == strip_timing(cli_plan(path, tmp_path / "cli.json", 2))


def test_roll_arrays_match_the_plan_file(default_plan):
    doc = json.loads(default_plan.to_json())
    rolls = [(seg, js) for seg, js in zip(default_plan.segments, doc["segments"]) if seg.mode == "roll"]
    assert rolls
    for seg, js in rolls:
        k = len(js["steps"])
        assert seg.times.shape == (k,) and seg.times.dtype == np.float64
        assert seg.centres.shape == (k, 3) and seg.centres.dtype == np.float64
        assert seg.quaternions.shape == (k, 4) and seg.quaternions.dtype == np.float64
        assert seg.faces.shape == (k, 3) and seg.faces.dtype == np.int32
        np.testing.assert_array_equal(seg.times, [s["t"] for s in js["steps"]])
        np.testing.assert_array_equal(seg.centres, [s["center"] for s in js["steps"]])
        np.testing.assert_array_equal(seg.quaternions, [s["rotation"] for s in js["steps"]])  # w, x, y, z
        np.testing.assert_array_equal(seg.faces, [s["face"] for s in js["steps"]])
        assert seg.primitives == [s["primitive"] for s in js["steps"]]
        np.testing.assert_allclose(np.linalg.norm(seg.quaternions, axis=1), 1.0, atol=1e-12)
        assert (seg.quaternions[:, 0] >= 0).all()


def de_boor_reference(control, degree, dt, t):
    """Cox-de Boor on the knots t_j = (j - p) dt (docs/plan.md), written independently here."""
    n = len(control)
    knots = [(j - degree) * dt for j in range(n + degree + 1)]
    t = min(max(t, 0.0), (n - degree) * dt)

    def basis(i, k):
        if k == 0:
            last = i == n - 1 and t == knots[n]
            return 1.0 if knots[i] <= t < knots[i + 1] or (last and knots[i] < knots[i + 1]) else 0.0
        a = (t - knots[i]) / (knots[i + k] - knots[i]) * basis(i, k - 1)
        b = (knots[i + k + 1] - t) / (knots[i + k + 1] - knots[i + 1]) * basis(i + 1, k - 1)
        return a + b

    # the closed last span: at the end only the last basis function is 1
    if t == knots[n]:
        return np.asarray(control[-1])
    return sum(basis(i, degree) * np.asarray(control[i]) for i in range(n))


def flights(plan):
    return [s for s in plan.segments if s.mode == "fly"]


def test_bspline_matches_the_plans_samples(default_plan):
    assert flights(default_plan)
    for f in flights(default_plan):
        assert f.control_points.shape[1] == 3 and f.control_points.dtype == np.float64
        t, p, v, a = f.samples
        assert t.shape == (len(t),) and p.shape == v.shape == a.shape == (len(t), 3)
        ep, ev, ea = f.evaluate(t)
        np.testing.assert_allclose(ep, p, atol=1e-9)
        np.testing.assert_allclose(ev, v, atol=1e-9)
        np.testing.assert_allclose(ea, a, atol=1e-9)
        for ti in t[:: max(1, len(t) // 7)]:
            ref = de_boor_reference(f.control_points, f.degree, f.knot_interval_s, float(ti))
            np.testing.assert_allclose(f.evaluate(float(ti))[0], ref, atol=1e-9)
        assert f.duration == pytest.approx((len(f.control_points) - f.degree) * f.knot_interval_s)
        st, sp, _, _ = f.sample(0.1)
        assert st[0] == 0.0 and st[-1] == pytest.approx(f.duration) and np.diff(st).max() <= 0.1 + 1e-12
        np.testing.assert_allclose(sp[-1], f.evaluate(f.duration)[0], atol=1e-12)
        np.testing.assert_allclose(np.gradient(sp[:, 0], st)[1:-1], f.evaluate(st)[1][1:-1, 0], atol=0.05)


def test_json_round_trip_and_bad_json(default_plan, tmp_path):
    text = default_plan.to_json()
    back = tensegrone.Plan.from_json(text).to_json()
    assert back == text  # every field, the run's extra ones (timings, attempts, guide) too
    path = tmp_path / "p.json"
    default_plan.write(str(path))
    assert path.read_text() == text
    assert tensegrone.Plan.read(str(path)).to_json() == back
    doc = json.loads(text)
    doc["cost"]["energy"] = "lots"
    with pytest.raises(tensegrone.InputError) as info:
        tensegrone.Plan.from_json(json.dumps(doc, indent=2), "broken.json")
    assert info.value.file == "broken.json" and "cost.energy" in info.value.field


def test_verify(default_scenario, default_plan):
    assert tensegrone.verify(default_scenario, default_plan) == []
    doc = json.loads(default_plan.to_json())
    roll = next(s for s in doc["segments"] if s["mode"] == "roll")
    roll["steps"][-1]["center"][2] += 0.5  # the body floats above its surface
    bad = tensegrone.Plan.from_json(json.dumps(doc))
    violations = tensegrone.verify(default_scenario, bad)
    assert violations and all(isinstance(v, tensegrone.Violation) for v in violations)
    assert any(v.rule.startswith("roll.") for v in violations), [str(v) for v in violations]


def test_plan_fields(default_plan, default_scenario):
    p = default_plan
    assert p.status == "solved" and p.seed == 1 and p.scenario == "default"
    assert p.scenario_sha256 == default_scenario.sha256
    assert set(p.cost) == {"energy", "roll_length_m", "fly_length_m", "rolls", "flights", "duration_s"}
    assert p.timing["total"] >= p.timing["world"] >= 0
    assert p.guide.legs and p.guide.legs[0].polyline.shape[1] == 3
    assert p.roadmap is not None and len(p.roadmap.guide_paths) >= 1
    assert p.nodes_body.shape == (12, 3) and p.takeoff_faces.dtype == np.int32


def test_no_plan_raises_with_the_reason():
    d = one_box_dict()
    d["world"]["obstacles"][0] = {"type": "box", "center": [5, 5, 2.5], "size": [0.5, 10, 5]}  # a wall
    d["robot"] = {"modes": ["roll"]}
    with pytest.raises(tensegrone.NoPlanError) as info:
        tensegrone.plan(tensegrone.scenario_from_dict(d))
    assert info.value.reason and info.value.reason in str(info.value)
    assert isinstance(info.value.roadmap, tensegrone.Roadmap)


def test_the_gil_is_released_while_planning(default_scenario):
    done, ticks = threading.Event(), [0]
    result = {}

    def work():
        result["plan"] = tensegrone.plan(default_scenario, seed=3, check=False)
        done.set()

    thread = threading.Thread(target=work)
    thread.start()
    while not done.is_set():
        ticks[0] += 1
        time.sleep(0)
    thread.join()
    assert ticks[0] > 100  # Python ran meanwhile
    # Threads planning at once give the same plans as one after the other.
    plans = [None] * 3
    threads = [threading.Thread(target=lambda i=i: plans.__setitem__(i, tensegrone.plan(default_scenario, seed=i + 1)))
               for i in range(3)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for i, p in enumerate(plans):
        assert strip_timing(p.to_json()) == strip_timing(tensegrone.plan(default_scenario, seed=i + 1).to_json())


def test_ctrl_c_stops_a_plan():
    # A roadmap budget of hours: only the stop flag ends it early.
    code = f"""
import signal, threading, time, yaml, os
import tensegrone
d = yaml.safe_load(open({str(ROOT / 'scenarios' / 'default.yaml')!r}))
for part in ('start', 'goal'): d[part]['on'] = d[part].pop(True)
d['planner'] = {{'time_limit_s': 3600, 'roadmap': {{'min_samples': 100000000, 'max_samples': 100000000,
                 'stall_draws': 100000000, 'max_time_s': 3600, 'samples_per_m3': 1000000}}}}
s = tensegrone.scenario_from_dict(d)
threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
t0 = time.monotonic()
try:
    tensegrone.plan(s)
    print('finished')
except KeyboardInterrupt:
    print('interrupted after', time.monotonic() - t0)
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    words = out.stdout.split()
    assert words[0] == "interrupted", out.stdout
    assert float(words[-1]) < 30.0


def _plan_energy(path):
    return tensegrone.plan(tensegrone.read_scenario(path), check=False).cost["energy"]


def test_a_forked_child_plans(default_path, default_plan):
    # The parent's worker thread does not exist in a child made by fork(): the child makes its own.
    import multiprocessing

    with multiprocessing.get_context("fork").Pool(1) as pool:
        assert pool.apply(_plan_energy, (str(default_path),)) == default_plan.cost["energy"]


def test_bad_overrides_raise(default_scenario):
    for kwargs in ({"time_limit_s": 0}, {"time_limit_s": -1.0}, {"improve_attempts": -1}):
        with pytest.raises(ValueError):
            tensegrone.plan(default_scenario, **kwargs)
    with pytest.raises(ValueError):
        tensegrone.roadmap(default_scenario, time_limit_s=float("nan"))
    with pytest.raises(TypeError):
        tensegrone.plan(default_scenario, seed=-1)  # seeds are in [0, 2^64)

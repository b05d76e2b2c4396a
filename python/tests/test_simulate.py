"""Simulation from Python: the CLI's trace bytes, the arrays against the plan and the trace file,
the gait table, closed loop, bad input naming the argument and the field, the GIL and Ctrl-C."""
import json
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import tensegrone
from conftest import run_cli, sha256_file


def without_timing(text):
    """The trace text without its last key, `timing` (outside the byte-identity rule)."""
    cut = text.find(',\n "timing"')
    assert cut > 0 and text.endswith("}\n")
    return text[:cut] + "\n}\n"


def cli_trace(short_roll, out, *args):
    run_cli("simulate", short_roll.scenario_path, short_roll.plan_path, "-o", out,
            "--gait", short_roll.gait_path, *args)
    return out.read_text()


def test_simulate_equals_the_clis_bytes(tmp_path, short_roll, short_roll_trace):
    want = cli_trace(short_roll, tmp_path / "t.json", "--runs", 2, "--seed", 5, "--perturb", "default")
    assert short_roll_trace.to_json(with_timing=False) == without_timing(want)
    assert without_timing(short_roll_trace.to_json()) == without_timing(want)
    # The gait as a file's path, run 2 alone: the same record as in the campaign.
    alone = tensegrone.simulate(short_roll.scenario, short_roll.plan, runs=50, run=2, seed=5,
                                perturb="default", gait=short_roll.gait_path)
    assert len(alone.runs) == 1 and alone.runs[0].run == 2
    two = json.loads(short_roll_trace.to_json())["runs"][1]
    assert json.loads(alone.to_json())["runs"][0] == two
    assert alone.gait_sha256 == short_roll_trace.gait_sha256 == tensegrone.Gait.read(str(short_roll.gait_path)).sha256


def test_a_perturbation_dict_is_its_spec(tmp_path, short_roll):
    spec = {"friction": (0.8, 1.2), "ground_tilt_deg": 1.5}
    t = tensegrone.simulate(short_roll.scenario, short_roll.plan, seed=3, perturb=spec, gait=short_roll.gait)
    assert t.perturb == "friction=0.8:1.2,ground_tilt_deg=1.5"
    assert set(t.runs[0].parameters) == {"friction", "ground_tilt_deg"}
    assert t.runs[0].parameters["ground_tilt_deg"] == 1.5
    assert 0.8 <= t.runs[0].parameters["friction"] <= 1.2
    want = cli_trace(short_roll, tmp_path / "t.json", "--seed", 3, "--perturb", t.perturb)
    assert t.to_json(with_timing=False) == without_timing(want)


def test_arrays_against_the_plan_and_the_file(short_roll, short_roll_trace):
    t = short_roll_trace
    assert t.scenario == "short-roll" and t.seed == 5 and t.perturb == "default"
    assert t.scenario_sha256 == short_roll.scenario.sha256
    assert t.plan_sha256 == sha256_file(short_roll.plan_path)
    assert t.gait_sha256 == sha256_file(short_roll.gait_path)
    doc = json.loads(t.to_json())
    roll = short_roll.plan.segments[0]
    assert len(t.runs) == 2
    for run, js in zip(t.runs, doc["runs"]):
        r = len(js["rolls"])
        assert r == len(roll.faces) - 1 == 2  # every planned roll executed
        for name, shape, dtype in (("roll_segments", (r,), np.int32), ("roll_steps", (r,), np.int32),
                                   ("planned_centres", (r, 3), np.float64), ("planned_yaw_deg", (r,), np.float64),
                                   ("planned_faces", (r, 3), np.int32), ("measured_times", (r,), np.float64),
                                   ("measured_centres", (r, 3), np.float64), ("measured_yaw_deg", (r,), np.float64),
                                   ("measured_faces", (r, 3), np.int32), ("measured_face_known", (r,), np.bool_)):
            a = getattr(run, name)
            assert a.shape == shape and a.dtype == dtype, name
        # The planned poses are the plan's steps 1.. (an independent source: the plan itself).
        np.testing.assert_array_equal(run.roll_steps, [1, 2])
        np.testing.assert_array_equal(run.planned_centres, roll.centres[1:])
        np.testing.assert_array_equal(run.planned_faces, roll.faces[1:])
        np.testing.assert_array_equal(run.measured_centres, [x["measured"]["center"] for x in js["rolls"]])
        np.testing.assert_array_equal(run.measured_yaw_deg, [x["measured"]["yaw_deg"] for x in js["rolls"]])
        p = len(js["path"])
        assert p > 10 and run.path_centres.shape == (p, 3) and run.path_faces.shape == (p, 3)
        np.testing.assert_array_equal(run.path_times, [x["t"] for x in js["path"]])
        known = [x["face"] is not None for x in js["path"]]
        np.testing.assert_array_equal(run.path_face_known, known)
        assert (run.path_faces[~run.path_face_known] == -1).all()
        np.testing.assert_array_equal(run.path_faces[run.path_face_known],
                                      [x["face"] for x in js["path"] if x["face"] is not None])
        assert run.verdict == js["verdict"] and run.seed == js["seed"] and run.parameters == js["parameters"]
        assert [leg["verdict"] for leg in run.legs] == [leg["verdict"] for leg in js["legs"]]
        assert run.sim_s == js["sim_s"] and run.steps == js["steps"] and not run.closed_loop
    assert t.summary == doc["summary"] and t.summary["runs"] == 2
    assert set(t.timing) == {"wall_s", "real_time_factor", "steps_per_s"}


def test_a_nominal_run_lands_as_planned(short_roll):
    t = tensegrone.simulate(short_roll.scenario, short_roll.plan, gait=short_roll.gait)
    run = t.runs[0]
    assert run.verdict == "reached", run.reason
    np.testing.assert_array_equal(run.measured_faces, run.planned_faces)
    assert run.measured_face_known.all()
    # Open loop from a sagging start: within 5 % of the rod length of the rigid rolls' centres.
    err = np.linalg.norm(run.measured_centres[:, :2] - run.planned_centres[:, :2], axis=1)
    assert err.max() < 0.05 * 0.8
    goal = np.asarray(short_roll.scenario.goal["position"][:2])
    assert run.end_error_m == pytest.approx(np.linalg.norm(run.path_centres[-1, :2] - goal), abs=0.02)
    assert t.summary["success_rate"] == 1.0


def test_trace_json_round_trip(tmp_path, short_roll_trace):
    text = short_roll_trace.to_json()
    assert tensegrone.Trace.from_json(text).to_json() == text
    path = tmp_path / "t.json"
    short_roll_trace.write(str(path))
    back = tensegrone.Trace.read(str(path))
    assert back.to_json() == text and back.executed is None
    np.testing.assert_array_equal(back.runs[1].measured_centres, short_roll_trace.runs[1].measured_centres)
    with pytest.raises(tensegrone.InputError) as info:
        tensegrone.Trace.from_json(text.replace('"verdict"', '"verdikt"', 1), "broken.json")
    assert info.value.file == "broken.json" and info.value.line > 0 and "verdi" in str(info.value)


def test_plan_json_keeps_the_runs_extra_fields(short_roll, default_plan):
    for p in (short_roll.plan, default_plan):
        text = p.to_json()
        back = tensegrone.Plan.from_json(text)
        assert back.to_json() == text
        assert back.timing == p.timing and back.attempts == p.attempts and p.attempts
        assert back.guide.graph == p.guide.graph and back.guide.cost == p.guide.cost
        assert [leg.mode for leg in back.guide.legs] == [leg.mode for leg in p.guide.legs]
        for a, b in zip(back.guide.legs, p.guide.legs):
            assert a.surface == b.surface
            np.testing.assert_array_equal(a.polyline, b.polyline)


def test_gait_table_and_its_file(short_roll, tmp_path):
    g = short_roll.gait
    # The plan's rolls, each once, in the body's order of rolls (docs/tensegrity.md).
    pairs = [(tuple(r["from"]), tuple(r["to"])) for r in g.rolls]
    assert set(pairs) == set(tensegrone.plan_rolls(short_roll.plan)) and len(pairs) == 2
    body = tensegrone.Tensegrity()
    faces = [tuple(f) for f in body.faces.tolist()]
    order = [(faces[a], faces[b]) for a, b in zip(body.rolls["from"], body.rolls["to"])]
    assert [order.index(pr) for pr in pairs] == sorted(order.index(pr) for pr in pairs)
    assert all(r["verified"] for r in g.rolls)
    assert g.rolls[0]["from"].dtype == np.int32 and all(0 <= c < 24 for r in g.rolls for c in r["cables"])
    assert g.search_settings.endswith("rolls=2 of 60") and g.seed == 1 and len(g.robot_sha256) == 64
    text = g.to_json()
    assert json.loads(text)["format"] == "tensegrone-gait/1"
    back = tensegrone.Gait.from_json(text)
    assert back.to_json() == text and back.sha256 == g.sha256
    assert short_roll.gait_path.read_text() == text
    with pytest.raises(tensegrone.InputError) as info:
        tensegrone.gait(short_roll.scenario, rolls=[((0, 4, 10), (0, 4, 10))])
    assert info.value.field == "rolls[0]" and "no roll of this body" in str(info.value)


def test_bad_input_names_the_argument_and_the_field(short_roll, tmp_path):
    sc, p, g = short_roll.scenario, short_roll.plan, short_roll.gait

    def fault(**kwargs):
        with pytest.raises(tensegrone.InputError) as info:
            tensegrone.simulate(kwargs.pop("scenario", sc), kwargs.pop("plan", p), **{"gait": g, **kwargs})
        return info.value

    e = fault(perturb="friction=0.7:1.3,frition=1")
    assert (e.file, e.field) == ("<simulate>", "perturb") and '"frition=1": unknown name' in e.faults[0].message
    assert fault(perturb={"friction": (0.7, 1.3, 2)}).field == "perturb"
    assert fault(faults="roll_fail@roll:1").field == "faults"  # needs closed_loop
    e = fault(closed_loop=True, faults=["cable_break:31@roll:1"])
    assert e.field == "faults" and "cable_break:31@roll:1" in str(e)
    assert fault(runs=0).field == "runs"
    assert fault(max_steps=0).field == "max_steps"
    # A gait file with a duplicate key: its line and column.
    text = short_roll.gait_path.read_text()
    dup = tmp_path / "dup.json"
    dup.write_text(text.replace('"seed"', '"seed": 2,\n "seed"', 1))
    e = fault(gait=str(dup))
    assert (e.file, e.line, e.column) == (str(dup), 5, 2) and 'the key "seed" is given twice' in str(e)
    # The plan of another scenario; a table made for other physics.
    other_text = short_roll.scenario_path.read_text()
    changed = tmp_path / "other.yaml"
    changed.write_text(other_text.replace("tolerance: 0.1", "tolerance: 0.2"))
    assert other_text != changed.read_text()
    e = fault(scenario=tensegrone.read_scenario(str(changed)))
    assert e.field == "plan.scenario_sha256" and "another scenario" in str(e)
    heavy = tmp_path / "heavy.yaml"
    heavy.write_text(other_text.replace("  modes:", "  physics:\n    rod_mass_kg: 0.5\n  modes:", 1))
    assert "rod_mass_kg" in heavy.read_text()
    e = fault(scenario=tensegrone.read_scenario(str(heavy)))
    assert e.field == "robot_sha256" and "another robot or physics" in str(e)
    unknown = tmp_path / "unknown.yaml"
    unknown.write_text("obstacles:\n  - {type: sphere, center: [1, 1]}\n")
    e = fault(closed_loop=True, unknown_obstacles=unknown)
    assert e.file == str(unknown) and e.line == 2


def test_closed_loop_repairs_a_lost_roll(short_roll):
    t = tensegrone.simulate(short_roll.scenario, short_roll.plan, gait=short_roll.gait, closed_loop=True,
                            faults="roll_fail@roll:1")
    run = t.runs[0]
    assert run.closed_loop and len(run.replans) >= 1
    first = run.replans[0]
    assert first["scope"] in ("leg", "mission", "none") and first["planning_ms"] >= 0 and first["why"]
    assert isinstance(t.executed, tensegrone.Plan)
    ex = json.loads(t.executed.to_json())
    assert ex["executed"] is True
    # The executed plan ends on the face the body was last measured on.
    assert list(t.executed.segments[-1].faces[-1]) == list(run.measured_faces[-1])
    assert json.loads(t.to_json())["runs"][0]["replans"][0]["why"] == first["why"]


def test_the_gil_is_released_while_simulating(short_roll):
    done, ticks, result = threading.Event(), [0], {}

    def work():
        result["trace"] = tensegrone.simulate(short_roll.scenario, short_roll.plan, gait=short_roll.gait)
        done.set()

    thread = threading.Thread(target=work)
    thread.start()
    while not done.is_set():
        ticks[0] += 1
        time.sleep(0)
    thread.join()
    assert ticks[0] > 100 and result["trace"].runs[0].verdict == "reached"


@pytest.mark.parametrize("call", ["simulate", "gait"])
def test_ctrl_c_stops_a_simulation_and_a_gait_search(short_roll, call):
    # A million runs, or the whole gait table (some 10 s of CPU): only the stop flag ends them early.
    work = {
        "simulate": f"tensegrone.simulate(s, tensegrone.Plan.read({str(short_roll.plan_path)!r}), runs=1000000, "
                    f"gait={str(short_roll.gait_path)!r})",
        "gait": "tensegrone.gait(s)",
    }[call]
    code = f"""
import os, signal, threading, time
import tensegrone
s = tensegrone.read_scenario({str(short_roll.scenario_path)!r})
threading.Timer(1.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
t0 = time.monotonic()
try:
    {work}
    print('finished')
except KeyboardInterrupt:
    print('interrupted after', time.monotonic() - t0)
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    words = out.stdout.split()
    assert words[0] == "interrupted", out.stdout
    assert float(words[-1]) < 30.0


def test_plot_draws_each_runs_path_beside_the_plan(short_roll, short_roll_trace):
    matplotlib = pytest.importorskip("matplotlib")  # optional: python3-matplotlib

    matplotlib.use("Agg")
    import tensegrone.plot as tplot

    t = short_roll_trace
    ax = tplot.trace(t)
    # The planned roll centres, then per run its path and its roll ends.
    assert len(ax.lines) == 1 + 2 * len(t.runs)
    np.testing.assert_array_equal(ax.lines[0].get_xydata(), t.runs[0].planned_centres[:, :2])
    for i, run in enumerate(t.runs):
        path, ends = ax.lines[1 + 2 * i], ax.lines[2 + 2 * i]
        np.testing.assert_array_equal(path.get_xydata(), run.path_centres[:, :2])
        np.testing.assert_array_equal(ends.get_xydata(), run.measured_centres[:, :2])
        assert path.get_label() == f"run {run.run}: {run.verdict}"
    ax3 = tplot.trace(t, plan=short_roll.plan, three_d=True, runs=[2])
    assert ax3.name == "3d" and len(ax3.lines) == len(short_roll.plan.segments) + 2
    xs, ys, zs = ax3.lines[-2].get_data_3d()
    np.testing.assert_array_equal(np.column_stack([xs, ys, zs]), t.runs[1].path_centres)
    tplot.scenario(short_roll.scenario, ax=tplot.trace(t))  # they draw onto the same axes

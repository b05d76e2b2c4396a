"""The example runs; tensegrone.plot draws; importing tensegrone needs no matplotlib."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import tensegrone
from conftest import ROOT


def test_the_example_runs(tmp_path):
    pytest.importorskip("matplotlib")
    env = dict(os.environ, MPLBACKEND="Agg")
    out = subprocess.run([sys.executable, str(ROOT / "examples" / "plan_and_plot.py"), "-o", str(tmp_path)],
                         capture_output=True, text=True, env=env, timeout=300)
    assert out.returncode == 0, out.stderr
    assert "energy" in out.stdout
    assert json.loads((tmp_path / "plan.json").read_text())["format"] == "tensegrone-plan/1"
    for name in ("plan-top.png", "plan-3d.png"):
        assert (tmp_path / name).read_bytes()[:4] == b"\x89PNG"


def test_the_simulation_example_runs(tmp_path):
    pytest.importorskip("matplotlib")
    env = dict(os.environ, MPLBACKEND="Agg")
    out = subprocess.run([sys.executable, str(ROOT / "examples" / "simulate_and_plot.py"), "-o", str(tmp_path),
                          "--runs", "2"], capture_output=True, text=True, env=env, timeout=300)
    assert out.returncode == 0, out.stderr
    assert "2 runs, success" in out.stdout
    trace = tensegrone.Trace.read(str(tmp_path / "trace.json"))
    assert len(trace.runs) == 2 and trace.perturb == "default"
    for name in ("trace-top.png", "trace-3d.png"):
        assert (tmp_path / name).read_bytes()[:4] == b"\x89PNG"


def test_import_needs_no_matplotlib():
    code = "import sys, tensegrone; print('matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_plot_draws_what_it_is_given(default_scenario, default_plan):
    matplotlib = pytest.importorskip("matplotlib")  # optional: python3-matplotlib

    matplotlib.use("Agg")
    import tensegrone.plot as tplot

    ax = tplot.scenario(default_scenario)
    assert len(ax.patches) == len(default_scenario.obstacles) + 1  # the goal's tolerance circle too
    before = len(ax.lines)
    tplot.plan(default_plan, ax)
    assert len(ax.lines) - before == len(default_plan.segments)
    roll = next(s for s in default_plan.segments if s.mode == "roll")
    drawn = [l for l in ax.lines[before:] if len(l.get_xdata()) == len(roll.centres)]
    assert any(np.allclose(l.get_xdata(), roll.centres[:, 0]) for l in drawn)
    ax3 = tplot.roadmap(default_plan.roadmap, three_d=True)
    assert ax3.name == "3d" and len(ax3.lines) >= len(default_plan.roadmap.edges)

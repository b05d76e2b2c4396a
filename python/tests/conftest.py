"""Shared fixtures: the source tree, the CLI next to the extension, scenario helpers."""
import hashlib
import os
import pathlib
import subprocess
import sys

import pytest
import yaml

import tensegrone

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
from simulate_and_plot import SHORT_ROLL  # noqa: E402  (the example's scenario)
CLI = os.environ.get("TENSEGRONE_CLI", str(ROOT / "build" / "bin" / "tensegrone"))


def strip_timing(text):
    """The plan text without its timing_ms block (as scripts/check-goldens.sh compares plans)."""
    out, skip = [], False
    for line in text.splitlines(keepends=True):
        if '"timing_ms"' in line:
            skip = True
        if skip:
            if "}" in line:
                skip = False
            continue
        out.append(line)
    return "".join(out)


def sha256_file(path):
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()


def run_cli(*args, check=True):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, check=check)


@pytest.fixture(scope="session")
def default_path():
    return ROOT / "scenarios" / "default.yaml"


@pytest.fixture(scope="session")
def default_scenario(default_path):
    return tensegrone.read_scenario(str(default_path))


@pytest.fixture(scope="session")
def default_plan(default_scenario):
    return tensegrone.plan(default_scenario)


@pytest.fixture()
def default_dict(default_path):
    d = yaml.safe_load(default_path.read_text())
    for part in ("start", "goal"):  # PyYAML reads the key `on` as True (YAML 1.1)
        d[part]["on"] = d[part].pop(True)
    return d


def one_box_dict(**box):
    """A small world with one box; the start and goal on either side of it."""
    b = {"type": "box", "center": [5, 5, 1], "size": [2, 2, 2]}
    b.update(box)
    return {
        "format": "tensegrone-scenario/1",
        "name": "one-box",
        "world": {"bounds": {"min": [0, 0, 0], "max": [10, 10, 5]}, "obstacles": [b]},
        "start": {"position": [1.5, 1.5], "on": "ground", "face": [0, 9, 10]},
        "goal": {"position": [8.5, 8.5], "on": "ground"},
    }


class ShortRoll:
    """The simulation example's two-roll ground plan, its scenario and a gait table of its two
    rolls, in files too."""

    def __init__(self, folder):
        self.scenario_path = folder / "short_roll.yaml"
        tensegrone.scenario_from_dict(SHORT_ROLL).write(str(self.scenario_path))
        self.scenario = tensegrone.read_scenario(str(self.scenario_path))
        self.plan = tensegrone.plan(self.scenario, seed=1)
        self.plan_path = folder / "plan.json"
        self.plan.write(str(self.plan_path))
        # Only the plan's rolls: a few seconds of CPU, the whole table some 10 s (docs/sim.md).
        self.gait = tensegrone.gait(self.scenario, rolls=self.plan)
        self.gait_path = folder / "gait.json"
        self.gait.write(str(self.gait_path))


@pytest.fixture(scope="session")
def short_roll(tmp_path_factory):
    return ShortRoll(tmp_path_factory.mktemp("short_roll"))


@pytest.fixture(scope="session")
def short_roll_trace(short_roll):
    """Two runs of the short plan in perturbed worlds."""
    return tensegrone.simulate(short_roll.scenario, short_roll.plan, runs=2, seed=5, perturb="default",
                               gait=short_roll.gait)

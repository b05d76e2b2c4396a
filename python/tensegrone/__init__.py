"""tensegrone: plan how a six-bar tensegrity robot with an octocopter rolls and flies (docs/python.md).

Every function forwards to the C++ library; arrays are numpy float64 (faces and indices int32),
quaternions are (w, x, y, z) as in the plan file. Importing tensegrone never needs matplotlib
(tensegrone.plot does).
"""
import os as _os

from ._tensegrone import (
    AIR,
    GROUND,
    Esdf,
    Fault,
    FlySegment,
    Gait,
    GuideLeg,
    GuidePath,
    InputError,
    NoPlanError,
    Obstacle,
    Plan,
    Pose,
    Roadmap,
    RollSegment,
    RunTrace,
    Scenario,
    Tensegrity,
    Trace,
    Violation,
    World,
    families,
    generate,
    read_scenario,
    roadmap,
    verify,
)
from . import _tensegrone, _yaml_text

__all__ = [
    "AIR", "GROUND", "Esdf", "Fault", "FlySegment", "Gait", "GuideLeg", "GuidePath", "InputError",
    "NoPlanError", "Obstacle", "Plan", "Pose", "Roadmap", "RollSegment", "RunTrace", "Scenario",
    "Tensegrity", "Trace", "Violation", "World", "families", "gait", "generate", "plan",
    "read_scenario", "roadmap", "scenario_from_dict", "simulate", "verify",
]


def scenario_from_dict(d, base_dir=None, label="<dict>"):
    """A scenario from a dict with the keys of the YAML file (docs/scenario.md).

    The dict is written as block YAML text and read by the same strict reader as a file,
    so the checks and the error texts are the file's: InputError names `label`, the line and
    column in that text, and the field. Relative paths (robot.tensegrity.primitives) are taken
    relative to base_dir (default: the current folder). The scenario's sha256 is that of its
    canonical YAML (Scenario.to_yaml()).
    """
    if not isinstance(d, dict):
        raise TypeError("scenario_from_dict needs a dict")
    text = _yaml_text.dump(d)
    folder = base_dir if base_dir is not None else _os.getcwd()
    return _tensegrone._scenario_from_text(text, label, folder)


def plan(scenario, seed=None, time_limit_s=None, improve_attempts=None, check=True):
    """Plans `scenario` as `tensegrone plan` does and returns a Plan.

    seed, time_limit_s and improve_attempts override the scenario's planner settings. The GIL is
    released while C++ plans (Python threads plan in parallel) and Ctrl-C stops the plan (raising
    KeyboardInterrupt). With check (the CLI's behaviour) the plan is verified and a failing plan
    raises RuntimeError. No plan raises NoPlanError with .reason and .roadmap.
    """
    return _tensegrone._plan(scenario, seed, time_limit_s, improve_attempts, check)


def plan_rolls(p):
    """The directed rolls a plan makes, in order: [(from_face, to_face), ...] as int tuples."""
    pairs = []
    for seg in p.segments:
        if seg.mode == "roll":
            faces = [tuple(f) for f in seg.faces.tolist()]
            pairs += list(zip(faces, faces[1:]))
    return pairs


def gait(scenario, seed=1, rolls=None, max_candidates_per_roll=64, max_roll_s=6.0):
    """Searches the cable command of each directed roll in simulation and returns a Gait.

    rolls=None searches every roll of the body, as `tensegrone gait SCENARIO --seed SEED` (about
    a minute of CPU, docs/sim.md). rolls may name only some, as (from_face, to_face) pairs or a Plan
    (the rolls it makes): a table of those alone, searched in the body's order (the commands may
    differ from a full table's). The GIL is released; Ctrl-C stops the search before its next
    candidate.
    """
    if isinstance(rolls, Plan):
        rolls = plan_rolls(rolls)
    elif rolls is not None:
        rolls = [(tuple(int(n) for n in a), tuple(int(n) for n in b)) for a, b in rolls]
    return _tensegrone._gait(scenario, seed, rolls, max_candidates_per_roll, max_roll_s)


def _perturb_text(perturb):
    """The --perturb SPEC of a str (as is), a dict {name: value or (low, high)} or None."""
    if perturb is None:
        return ""
    if isinstance(perturb, dict):
        items = []
        for name, v in perturb.items():
            if isinstance(v, (tuple, list)):
                if len(v) != 2:
                    _tensegrone._bad_argument("simulate", "perturb", f"{name}: give a value or (low, high)")
                items.append(f"{name}={float(v[0])!r}:{float(v[1])!r}")
            else:
                items.append(f"{name}={float(v)!r}")
        return ",".join(items)
    return str(perturb)


def simulate(scenario, plan, runs=1, seed=1, run=None, perturb=None, gait=None, closed_loop=False,
             faults=None, unknown_obstacles=None, sensing_range=None, max_steps=20_000_000):
    """Executes `plan` in simulation as `tensegrone simulate` does and returns a Trace.

    runs, seed, run (run K alone), perturb (None, "default", a SPEC str or a dict), gait (a Gait,
    a gait file's path, or None: the whole table is searched first), closed_loop, faults
    (a str or a list of fault texts), unknown_obstacles (a YAML file's path), sensing_range and
    max_steps mean what the CLI's options mean (docs/trace.md, docs/execute.md). Bad input raises
    InputError naming the argument (or the file) and the field. The GIL is released while it runs;
    Ctrl-C stops it (raising KeyboardInterrupt).
    """
    if gait is not None and not isinstance(gait, Gait):
        gait = Gait.read(_os.fspath(gait))
    if faults is not None and not isinstance(faults, str):
        faults = ",".join(faults)
    obstacles = "" if unknown_obstacles is None else _os.fspath(unknown_obstacles)
    return _tensegrone._simulate(scenario, plan, gait, runs, seed, 0 if run is None else run,
                                 _perturb_text(perturb), closed_loop, faults or "", obstacles,
                                 sensing_range, max_steps)

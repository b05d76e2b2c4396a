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
    GuideLeg,
    GuidePath,
    InputError,
    NoPlanError,
    Obstacle,
    Plan,
    Pose,
    Roadmap,
    RollSegment,
    Scenario,
    Tensegrity,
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
    "AIR", "GROUND", "Esdf", "Fault", "FlySegment", "GuideLeg", "GuidePath", "InputError",
    "NoPlanError", "Obstacle", "Plan", "Pose", "Roadmap", "RollSegment", "Scenario", "Tensegrity",
    "Violation", "World", "families", "generate", "plan", "read_scenario", "roadmap",
    "scenario_from_dict", "verify",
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

"""Scenarios from files, dicts and the generator: the reader's checks and texts, digests, YAML."""
import hashlib

import numpy as np
import pytest

import tensegrone
from conftest import one_box_dict, run_cli, sha256_file


def test_read_scenario_fields(default_scenario, default_path):
    s = default_scenario
    assert s.name == "default"
    assert s.sha256 == sha256_file(default_path)
    assert s.bounds.shape == (2, 3) and s.bounds.dtype == np.float64
    np.testing.assert_array_equal(s.bounds, [[0, 0, 0], [30, 30, 8]])
    assert [o.type for o in s.obstacles] == ["box", "box", "box", "cylinder", "cylinder", "prism", "sphere"]
    assert s.obstacles[5].polygon.shape == (5, 2)
    assert s.start["face"].dtype == np.int32 and list(s.start["face"]) == [0, 9, 10]
    assert s.start["on"] == tensegrone.GROUND
    assert s.seed == 1 and s.time_limit_s == 2.0


def test_dict_gives_the_files_scenario(default_dict, default_scenario):
    s = tensegrone.scenario_from_dict(default_dict)
    assert s.to_yaml() == default_scenario.to_yaml()
    # Not read from a file: the digest of its canonical YAML.
    assert s.sha256 == hashlib.sha256(s.to_yaml().encode()).hexdigest()


def test_write_reads_back_with_the_same_digest(tmp_path, default_dict):
    s = tensegrone.scenario_from_dict(default_dict)
    path = tmp_path / "s.yaml"
    s.write(str(path))
    back = tensegrone.read_scenario(str(path))
    assert back.sha256 == s.sha256 == sha256_file(path)
    assert back.to_yaml() == s.to_yaml()


@pytest.mark.parametrize(
    "change, field",
    [
        (lambda d: d["world"]["bounds"].update(max=[30, 30, "high"]), "world.bounds.max[2]"),
        (lambda d: d["start"].update(face=[0, 1, 2]), "start.face"),
        (lambda d: d["planner"].update(colour="red"), "planner.colour"),
        (lambda d: d["world"]["obstacles"][1].update(size=[4, -4, 2]), "world.obstacles[1].size[1]"),
        (lambda d: d["planner"].update(time_limit_s=float("nan")), "planner.time_limit_s"),
    ],
)
def test_bad_dict_raises_the_files_error(tmp_path, default_dict, change, field):
    change(default_dict)
    with pytest.raises(tensegrone.InputError) as info:
        tensegrone.scenario_from_dict(default_dict)
    e = info.value
    assert isinstance(e, ValueError)
    assert e.field == field, str(e)
    assert e.file == "<dict>" and e.line > 0 and e.column > 0
    assert str(e.faults[0]).startswith(f"<dict>:{e.line}:{e.column}: {field}: ")
    # The same fault in a YAML file: the CLI reports the same field and message.
    bad = tmp_path / "bad.yaml"
    bad.write_text(__import__("yaml").safe_dump(default_dict))
    cli = run_cli("validate", bad, check=False)
    assert cli.returncode == 2
    assert f"{field}: {e.faults[0].message}" in cli.stdout + cli.stderr


def test_geometric_fault_is_an_input_error():
    d = one_box_dict()
    d["start"]["position"] = [5, 5]  # inside the box
    with pytest.raises(tensegrone.InputError) as info:
        tensegrone.scenario_from_dict(d)
    assert info.value.field.startswith("start")


def test_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(tensegrone.InputError) as info:
        tensegrone.read_scenario(str(tmp_path / "none.yaml"))
    assert "none.yaml" in str(info.value)


def test_not_a_dict():
    with pytest.raises(TypeError):
        tensegrone.scenario_from_dict([1, 2])


def test_numpy_values_in_a_dict():
    d = one_box_dict(center=np.array([5.0, 5.0, 1.0]), size=np.float64(2.0) * np.ones(3))
    assert tensegrone.scenario_from_dict(d).to_yaml() == tensegrone.scenario_from_dict(one_box_dict()).to_yaml()


def test_generate_matches_the_cli(tmp_path):
    assert "city" in tensegrone.families()
    s = tensegrone.generate("city", 3)
    path = tmp_path / "city.yaml"
    run_cli("generate", "city", "--seed", 3, "-o", path)
    body = "".join(l for l in path.read_text().splitlines(keepends=True) if not l.startswith("#"))
    assert s.to_yaml() == body
    with pytest.raises(tensegrone.InputError):
        tensegrone.generate("moon", 1)

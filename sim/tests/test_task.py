import json
import subprocess

import pytest

from fixtureless_sim import task
from fixtureless_sim.replay import MotionError, load_motion

from conftest import ROOT


def resolved(fixtureless_bin, name):
    out = subprocess.run([fixtureless_bin, "check", str(ROOT / "examples" / "tasks" / f"{name}.toml"),
                          "--json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def test_the_resolved_task_is_read_not_the_toml(fixtureless_bin, tmp_path):
    d = resolved(fixtureless_bin, "t-shape")
    # The centre of mass is the one the planner computed (the area centroid).
    t = task.from_resolved(d, "t.json")
    assert t.center_of_mass == pytest.approx((-22.5, -25.0 * 625.0 / 2375.0))
    assert t.pressure_constant == 0.6  # the default, filled in by fixtureless
    assert set(t.pushers) == {p["name"] for p in d["pushers"]}
    assert all(p.friction > 0 for p in t.pushers.values())
    # The same through a file, and through the binary on the TOML.
    p = tmp_path / "t.json"
    p.write_text(json.dumps(d))
    assert task.load(p) == t
    assert task.load(ROOT / "examples" / "tasks" / "t-shape.toml") == t


def test_missing_values_and_bad_files_are_exceptions_naming_the_field(tmp_path):
    d = {"name": "x", "object": {"polygon": [[0, 0], [1, 0], [0, 1]], "center_of_mass": [0, 0],
                                 "mass": 1.0, "thickness": None},
         "fingers": {"radius": 1.0, "pressure_constant": 0.6, "friction": 0.5, "grasp_force": 10},
         "pushers": [], "goal": [0, 0, 0]}
    with pytest.raises(task.TaskError) as e:
        task.from_resolved(d, "x.json")
    assert e.value.field == "object.thickness" and "x.json" in str(e.value)
    with pytest.raises(task.TaskError, match="not a resolved task"):
        task.from_resolved({"name": "x"}, "x.json")
    p = tmp_path / "bad.json"
    p.write_text("{nope")
    with pytest.raises(task.TaskError, match="bad.json"):
        task.load(p)
    with pytest.raises(MotionError, match="waypoints"):
        (tmp_path / "m.json").write_text('{"waypoints": []}')
        load_motion(tmp_path / "m.json")


def test_an_invalid_task_file_reports_the_bindings_message(bindings, tmp_path):
    p = tmp_path / "t.toml"
    p.write_text((ROOT / "examples" / "tasks" / "t-shape.toml").read_text().replace("radius = 8", "radius = -8"))
    with pytest.raises(task.TaskError, match="fingers.radius: must be > 0") as e:
        task.load(p)
    assert e.value.field == "fingers.radius"


def test_a_task_file_is_read_by_the_bindings_as_check_json_prints_it(bindings, fixtureless_bin):
    path = ROOT / "examples" / "tasks" / "t-shape.toml"
    assert task.resolve(path) == resolved(fixtureless_bin, "t-shape")

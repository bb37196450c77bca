"""Fingers and the feature in MuJoCo: on a ledge at least as deep as the
object is thick, the scene gives the fingers plates that collide with the
ledge; a plan made for that ledge never touches it, and a plan made for
fingers that pass beside the ledge runs into it where the planner says."""

import json
import re
import pathlib
import subprocess

import mujoco
import pytest

from fixtureless_sim import replay, scene
from fixtureless_sim.task import from_resolved

ROOT = pathlib.Path(__file__).resolve().parents[2]
SQUARE = (ROOT / "examples/tasks/hard/square-turn-180.toml").read_text()
DEEP = SQUARE.replace("[task]", "[feature]\ndepth = 30\n\n[task]")


def _files(exe, tmp, name, text):
    """The task file, its plan (seed 1) and motion, by the binary."""
    task = tmp / f"{name}.toml"
    task.write_text(text)
    plan, motion = tmp / f"{name}.plan.json", tmp / f"{name}.motion.json"
    subprocess.run([exe, "plan", str(task), "-o", str(plan)], check=True, capture_output=True)
    subprocess.run([exe, "execute", str(task), str(plan), "-o", str(motion)], check=True, capture_output=True)
    resolved = json.loads(subprocess.run([exe, "check", str(task), "--json"], check=True,
                                         capture_output=True, text=True).stdout)
    return task, plan, replay.load_motion(motion), from_resolved(resolved, name)


def _pushes(motion):
    """Per waypoint, the index of the push it belongs to (a push starts
    where a push phase follows another phase); -1 before the first."""
    k, out, prev = -1, [], None
    for w in motion["waypoints"]:
        if w["phase"] == "push" and prev != "push":
            k += 1
        out.append(k)
        prev = w["phase"]
    return out


def _through_push(motion, last):
    """The motion up to the end of push `last` (0-based)."""
    wps, ks = motion["waypoints"], _pushes(motion)
    keep = [w for w, k in zip(wps, ks) if k < last or (k == last and w["phase"] == "push")]
    return dict(motion, waypoints=keep)


def test_a_deep_ledge_gives_the_fingers_colliding_plates(fixtureless_bin, tmp_path):
    _, _, motion, task = _files(fixtureless_bin, tmp_path, "deep", DEEP)
    model = mujoco.MjModel.from_xml_string(scene.build(task, motion["feature"], (0, 0, 0), (0, 0, 0)))
    names = {model.pair(k).name for k in range(model.npair)}
    assert {"finger_l", "finger_r"} <= names
    assert model.geom("ledge").size[1] == pytest.approx(0.015)
    # A thin ledge (no depth): no plates, the fingers pass beside it.
    _, _, m2, task2 = _files(fixtureless_bin, tmp_path, "thin", SQUARE)
    model2 = mujoco.MjModel.from_xml_string(scene.build(task2, m2["feature"], (0, 0, 0), (0, 0, 0)))
    assert mujoco.mj_name2id(model2, mujoco.mjtObj.mjOBJ_GEOM, "finger_l") == -1


def test_a_plan_for_the_deep_ledge_never_touches_it(fixtureless_bin, tmp_path):
    _, _, motion, task = _files(fixtureless_bin, tmp_path, "deep", DEEP)
    r = replay.replay(task, _through_push(motion, 1))
    assert r.finger_hit_ledge_s is None
    assert not r.grasp_lost


def test_a_plan_whose_fingers_pass_beside_runs_into_a_deep_ledge(fixtureless_bin, tmp_path):
    _, plan, motion, _ = _files(fixtureless_bin, tmp_path, "thin", SQUARE)
    deep = tmp_path / "deep.toml"
    deep.write_text(DEEP)
    check = subprocess.run([fixtureless_bin, "verify", str(deep), str(plan)], capture_output=True, text=True)
    # The planner's model: the first step whose finger is in the ledge.
    out = check.stdout + check.stderr
    assert check.returncode != 0 and "a finger runs into the feature" in out
    first = min(int(m) for m in re.findall(r"step (\d+) \(pusher [^)]*\): a finger runs into", out))
    resolved = json.loads(subprocess.run([fixtureless_bin, "check", str(deep), "--json"], check=True,
                                         capture_output=True, text=True).stdout)
    task = from_resolved(resolved, "deep")
    # Consecutive steps of one pusher are one push phase of the motion:
    # the faulted step's phase is the number of pusher changes before it.
    steps = json.loads(plan.read_text())["steps"]
    seg = sum(steps[i]["pusher"] != steps[i - 1]["pusher"] for i in range(1, first))
    for f in scene.features_of(motion):
        f["depth"] = 30.0
    motion = _through_push(motion, seg)
    r = replay.replay(task, motion)
    assert r.finger_hit_ledge_s is not None
    wps, ks = motion["waypoints"], _pushes(motion)
    # After the last push whose fingers the planner found clear (if any),
    # on the way to or during the one it faults.
    before = [w["t"] for w, k in zip(wps, ks) if k == seg - 1 and w["phase"] == "push"]
    earliest = max(before) if before else 0.0
    faulted_end = max(w["t"] for w, k in zip(wps, ks) if k == seg and w["phase"] == "push")
    assert earliest - 1e-6 < r.finger_hit_ledge_s <= faulted_end + 1e-6

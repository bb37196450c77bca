"""A workcell in MuJoCo (issue 22): every feature of the task is in the
scene with its own friction and height, the replay reports the feature of
each push, and a touch of a feature outside a push on it is caught."""

import json
import pathlib
import subprocess

import mujoco
import pytest

from fixtureless_sim import replay, scene
from fixtureless_sim.task import from_resolved

ROOT = pathlib.Path(__file__).resolve().parents[2]
TASK = ROOT / "examples/tasks/workcell/square-edge-block.toml"


@pytest.fixture(scope="module")
def files(fixtureless_bin, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("workcell")
    plan, motion = tmp / "plan.json", tmp / "motion.json"
    subprocess.run([fixtureless_bin, "plan", str(TASK), "-o", str(plan)], check=True, capture_output=True)
    subprocess.run([fixtureless_bin, "execute", str(TASK), str(plan), "-o", str(motion)], check=True,
                   capture_output=True)
    resolved = json.loads(subprocess.run([fixtureless_bin, "check", str(TASK), "--json"], check=True,
                                         capture_output=True, text=True).stdout)
    return replay.load_motion(motion), from_resolved(resolved, "square-edge-block")


def test_the_scene_has_every_feature_with_its_friction_and_height(files):
    motion, task = files
    features = scene.features_of(motion)
    assert [f["name"] for f in features] == ["table-edge", "block"]
    model = mujoco.MjModel.from_xml_string(scene.build(task, features, (0, 50, 0), (0, 50, 0)))
    edge, block = model.geom("ledge"), model.geom("ledge_1")
    # Both stand on the floor the block's height sets (z = -40 mm): the
    # edge 40 mm tall, the block 50 mm, each with its top at its position.
    assert edge.size[2] * 2 == pytest.approx(0.040)
    assert block.size[2] * 2 == pytest.approx(0.050)
    assert block.pos[2] + block.size[2] == pytest.approx(0.010)
    frictions = {model.pair(k).name: model.pair_friction[k, 0] for k in range(model.npair)}
    assert frictions["ledge0"] == pytest.approx(0.5)
    assert frictions["ledge_1_0"] == pytest.approx(0.6)


def test_the_replay_reports_each_push_s_feature_and_no_stray_touch(files):
    motion, task = files
    r = replay.replay(task, motion)
    assert {s.feature for s in r.segments} == {"table-edge", "block"}
    assert r.stray_touch is None
    assert not r.grasp_lost
    assert all(s.max_dx_mm < 0.2 and s.max_dz_mm < 0.1 for s in r.segments)
    assert r.final_error_mm < 1.0 and r.final_error_deg < 1.0


def test_a_touch_of_another_feature_than_the_push_s_is_caught(files):
    motion, task = files
    # The first push only, said to be on the other feature: the object then
    # rests on a feature the motion does not push on.
    wps = motion["waypoints"]
    first = next(i for i, w in enumerate(wps) if w["phase"] == "push")
    end = next(i for i in range(first, len(wps)) if wps[i]["phase"] != "push")
    other = {"table-edge": "block", "block": "table-edge"}[wps[first]["feature"]]
    cut = [dict(w, feature=other) if i >= first else w for i, w in enumerate(wps[:end])]
    r = replay.replay(task, dict(motion, waypoints=cut))
    assert r.stray_touch is not None
    assert r.stray_touch["feature"] == wps[first]["feature"]


BRACKET = ROOT / "examples/tasks/workcell/l-bracket-edge-block.toml"


@pytest.fixture(scope="module")
def bracket(fixtureless_bin, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("bracket")
    plan, motion = tmp / "plan.json", tmp / "motion.json"
    subprocess.run([fixtureless_bin, "plan", str(BRACKET), "-o", str(plan)], check=True, capture_output=True)
    subprocess.run([fixtureless_bin, "execute", str(BRACKET), str(plan), "-o", str(motion)], check=True,
                   capture_output=True)
    resolved = json.loads(subprocess.run([fixtureless_bin, "check", str(BRACKET), "--json"], check=True,
                                         capture_output=True, text=True).stdout)
    return replay.load_motion(motion), from_resolved(resolved, "l-bracket-edge-block")


def test_an_inner_face_on_the_block_sits_right_though_the_part_is_placed_half_a_millimetre_off(bracket):
    # The L-bracket's inner face 3 is 4 mm longer than the block is wide.
    # Its stretch on the block once started at the inner corner, the other
    # arm flush against the block's side: a part arriving in the grasp a
    # little off (the pushes before leave it some hundredths of a
    # millimetre off) landed that arm on the block's corner, and the push
    # drifted 17-22 mm and 17-21 degrees (docs/simulation.md). The stretch
    # now keeps the arm the block's side clearance (1 mm) off its side:
    # the first push on face 3, from the turn before it, with the part
    # 0.5 mm off towards the block, still sits on the block and sticks.
    motion, task = bracket
    wps = motion["waypoints"]
    push = next(i for i, w in enumerate(wps) if w["phase"] == "push" and w["pusher"] == "face-3@block")
    turn = next(i for i in range(push, -1, -1) if wps[i]["phase"] == "turn")
    start = next(i for i in range(turn, -1, -1) if wps[i]["phase"] != "turn") + 1
    end = next(i for i in range(push, len(wps)) if wps[i]["phase"] != "push")
    block = next(f for f in scene.features_of(motion) if f["name"] == "block")
    x, z, theta = wps[start]["object"]
    toward = 1.0 if block["position"][0] > x else -1.0
    cut = [dict(w, t=w["t"] - wps[start]["t"]) for w in wps[start:end]]
    cut[0] = dict(cut[0], object=[x + 0.5 * toward, z, theta])
    r = replay.replay(task, dict(motion, waypoints=cut))
    assert [s.pusher for s in r.segments] == ["face-3@block"]
    s = r.segments[0]
    assert s.max_dx_mm < 0.2 and s.max_dz_mm < 0.1 and s.max_dtheta_deg < 0.5, s
    assert not r.grasp_lost

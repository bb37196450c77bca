"""The orientation error in MuJoCo: the paper's T plan, squeezing almost
nothing (0.02 N) during its pushes, holds with the world tilted by its
bar-left push's tolerance (9.6°, `fixtureless check`) and slips beyond it
on the side where `fixtureless sweep --tilt` predicts a slip."""

import json
import pathlib
import subprocess

from fixtureless_sim import replay
from fixtureless_sim.task import from_resolved

ROOT = pathlib.Path(__file__).resolve().parents[2]
T = ROOT / "examples/tasks/t-shape.toml"


def _motion(exe, tmp):
    plan, motion = tmp / "t.json", tmp / "t-motion.json"
    subprocess.run([exe, "plan", str(T), "-o", str(plan)], check=True, capture_output=True)
    subprocess.run([exe, "execute", str(T), str(plan), "-o", str(motion)], check=True, capture_output=True)
    resolved = json.loads(subprocess.run([exe, "check", str(T), "--json"], check=True,
                                         capture_output=True, text=True).stdout)
    return plan, replay.load_motion(motion), from_resolved(resolved, "t-shape")


def _predicted_slip(exe, plan, tilt):
    out = subprocess.run([exe, "sweep", str(T), str(plan), "--tilt", str(tilt), "--mass", "0.062",
                          "--grasp-force", "0.02", "--finger-friction", "0.8", "--json"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)["slipping_pairs"] > 0


def test_tilted_within_the_tolerance_holds_and_beyond_it_slips_where_predicted(fixtureless_bin, tmp_path):
    plan, motion, task = _motion(fixtureless_bin, tmp_path)
    held = replay.replay(task, motion, tilt_deg=-9.6, push_grasp_force=0.02)
    assert not _predicted_slip(fixtureless_bin, plan, -9.6)
    assert not held.grasp_lost
    assert all(s.max_dx_mm < 0.2 and s.max_dz_mm < 0.1 for s in held.segments), held.segments
    assert _predicted_slip(fixtureless_bin, plan, -15)
    slipped = replay.replay(task, motion, tilt_deg=-15, push_grasp_force=0.02)
    first = slipped.segments[0]
    assert first.pusher == "bar-left"
    assert first.max_dtheta_deg > 1.0 or first.max_dx_mm > 0.2, first

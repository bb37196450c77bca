"""The cone margin in MuJoCo (docs/task-format.md, "MuJoCo evidence"): the
paper's T with a pusher friction interval [0.4, 0.6], replayed with the
ledge at 0.4 (the low end) at the default sweep's hardest point (0.062 kg,
30 N, finger friction 1.0). A plan on the cones' boundary (margin 0, as the
planner made it before each first push's end and middle were tried in turn;
kept in `data/`) slides the pad diagonally along the ledge in its
stem-bottom push and creeps past the paper's 0.2 mm; the default plan keeps
the preferred margin and holds."""

import json
import pathlib
import subprocess

from fixtureless_sim import replay
from fixtureless_sim.task import from_resolved

ROOT = pathlib.Path(__file__).resolve().parents[2]
T = (ROOT / "examples/tasks/t-shape.toml").read_text().replace("friction = 0.5", "friction = [0.4, 0.6]")
HARDEST = dict(mass=0.062, grasp_force=30.0, finger_friction=1.0)


BOUNDARY = pathlib.Path(__file__).resolve().parent / "data" / "t-interval-boundary.plan.json"


def _replay(exe, tmp, name, flags, recorded=None):
    task = tmp / "t.toml"
    task.write_text(T)
    plan, motion = tmp / f"{name}.plan.json", tmp / f"{name}.motion.json"
    if recorded is None:
        subprocess.run([exe, "plan", str(task), "-o", str(plan), *flags], check=True, capture_output=True)
    else:
        plan.write_text(recorded.read_text())
    subprocess.run([exe, "execute", str(task), str(plan), "-o", str(motion)], check=True, capture_output=True)
    resolved = json.loads(subprocess.run([exe, "check", str(task), "--json"], check=True,
                                         capture_output=True, text=True).stdout)
    r = replay.replay(from_resolved(resolved, "t"), replay.load_motion(motion), **HARDEST)
    return json.loads(plan.read_text()), r


def test_the_default_margin_holds_where_the_boundary_creeps(fixtureless_bin, tmp_path):
    plan, r = _replay(fixtureless_bin, tmp_path, "default", [])
    assert plan["cone_margin"] >= 0.2  # a preferred margin, kept at no switch
    assert plan["pusher_switches"] == 1
    assert not r.grasp_lost
    assert max(s.max_dx_mm for s in r.segments) < 0.2
    assert max(s.max_dz_mm for s in r.segments) < 0.1

    edge, r0 = _replay(fixtureless_bin, tmp_path, "edge", [], recorded=BOUNDARY)
    assert "cone_margin" not in edge and edge["pusher_switches"] == 1
    assert not r0.grasp_lost  # it creeps, it does not fall
    stem = [s for s in r0.segments if s.pusher == "stem-bottom"]
    assert stem and max(s.max_dx_mm for s in stem) > 0.2

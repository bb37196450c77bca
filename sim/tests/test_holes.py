"""Holes in MuJoCo (issue 23): the object's convex pieces leave the bore
out, the inertia is the ring's, and the nut's plan replays with the grasp
kept and the drift within the paper's bounds."""

import json
import math
import pathlib
import subprocess

import mujoco
import pytest

from fixtureless_sim import replay, scene
from fixtureless_sim.geometry import area
from fixtureless_sim.task import from_resolved, polar_moment_per_area

ROOT = pathlib.Path(__file__).resolve().parents[2]
NUT = ROOT / "examples/tasks/holes/hex-nut-bore.toml"


@pytest.fixture(scope="module")
def nut(fixtureless_bin, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("nut")
    plan, motion = tmp / "plan.json", tmp / "motion.json"
    subprocess.run([fixtureless_bin, "plan", str(NUT), "-o", str(plan)], check=True, capture_output=True)
    subprocess.run([fixtureless_bin, "execute", str(NUT), str(plan), "-o", str(motion)], check=True,
                   capture_output=True)
    resolved = json.loads(subprocess.run([fixtureless_bin, "check", str(NUT), "--json"], check=True,
                                         capture_output=True, text=True).stdout)
    return resolved, replay.load_motion(motion), from_resolved(resolved, "nut")


def test_the_scene_leaves_the_bore_out_with_the_ring_s_inertia(nut):
    resolved, motion, task = nut
    assert len(task.holes) == 1
    model = mujoco.MjModel.from_xml_string(scene.build(task, scene.features_of(motion), (0, 50, 0), (0, 50, 0)))
    pieces = [model.mesh(k) for k in range(model.nmesh)]
    assert len(pieces) > 4
    # The pieces' areas (each mesh is the piece extruded) sum to the ring's.
    total = 0.0
    for k in range(model.nmesh):
        adr, n = model.mesh_vertadr[k], model.mesh_vertnum[k]
        v = model.mesh_vert[adr:adr + n]
        front = [(x * 1e3, z * 1e3) for x, y, z in v if y < 0]
        c = (sum(p[0] for p in front) / len(front), sum(p[1] for p in front) / len(front))
        front.sort(key=lambda p: math.atan2(p[1] - c[1], p[0] - c[0]))
        total += area(front)
    assert total == pytest.approx(resolved["object"]["area"], rel=1e-6)
    body = model.body("object")
    j = task.mass * polar_moment_per_area(task.polygon, task.center_of_mass, task.holes) * 1e-6
    assert body.inertia[1] == pytest.approx(j, rel=1e-9)
    # At the same mass, more than the solid hexagon's: the ring's material
    # lies farther out.
    assert j > task.mass * polar_moment_per_area(task.polygon, task.center_of_mass) * 1e-6


def test_the_nut_s_plan_replays_with_the_grasp_kept(nut):
    _, motion, task = nut
    r = replay.replay(task, motion)
    assert not r.grasp_lost and r.stray_touch is None
    assert all(s.max_dx_mm < 0.2 and s.max_dz_mm < 0.1 for s in r.segments)
    assert r.final_error_mm < 1.0 and r.final_error_deg < 1.0

import math
import pathlib

import mujoco
import pytest

from fixtureless_sim import scene, task

ROOT = pathlib.Path(__file__).resolve().parents[2]


def load(name):
    return task.load(ROOT / "examples" / "tasks" / f"{name}.toml")


def test_scene_compiles_with_one_geom_per_convex_piece(bindings):
    t = load("t-shape")
    xml = scene.build(t, {"position": [0, 0], "width": 70}, (0, 50, 0), (0, 50, 0))
    m = mujoco.MjModel.from_xml_string(xml)
    obj = m.body("object").id
    assert sum(1 for g in range(m.ngeom) if m.geom_bodyid[g] == obj) == 2
    assert m.body_mass[obj] == pytest.approx(t.mass)
    assert m.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC


def test_a_ledge_is_a_box_and_an_unknown_kind_is_refused(bindings):
    t = load("t-shape")
    ledge = {"kind": "ledge", "position": [0, 0], "width": 70}
    m = mujoco.MjModel.from_xml_string(scene.build(t, ledge, (0, 50, 0), (0, 50, 0)))
    assert m.geom_type[m.geom("ledge").id] == mujoco.mjtGeom.mjGEOM_BOX
    with pytest.raises(ValueError, match="'rod'"):
        scene.build(t, {"kind": "rod", "position": [0, 0], "width": 6}, (0, 50, 0), (0, 50, 0))


def test_theta_y_convention_maps_to_mujoco():
    # +θ about +y turns x towards −z: clockwise as drawn, the project's θ_y.
    m = mujoco.MjModel.from_xml_string(
        f'<mujoco><worldbody><body name="b" quat="{" ".join(map(str, scene.quat_y(math.pi / 2)))}">'
        '<geom size="0.1"/></body></worldbody></mujoco>')
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    x_axis = d.xmat[m.body("b").id].reshape(3, 3)[:, 0]
    assert x_axis == pytest.approx([0, 0, -1], abs=1e-12)


def test_missing_thickness_is_named(tmp_path, bindings):
    text = (ROOT / "examples" / "tasks" / "t-shape.toml").read_text().replace("thickness = 25\n", "")
    p = tmp_path / "t.toml"
    p.write_text(text)
    with pytest.raises(task.TaskError, match="object.thickness") as e:
        task.load(p)
    assert e.value.field == "object.thickness"


def test_the_ledge_is_as_tall_as_the_task_says(bindings):
    t = load("t-shape")
    for feature, height_m in [({"position": [0, 5], "width": 70}, 0.02),
                              ({"position": [0, 5], "width": 70, "height": 45}, 0.045)]:
        m = mujoco.MjModel.from_xml_string(scene.build(t, feature, (0, 50, 0), (0, 50, 0)))
        g = m.geom("ledge")
        assert g.size[2] * 2 == pytest.approx(height_m)
        # Its top at the feature's top either way.
        assert g.pos[2] + g.size[2] == pytest.approx(0.005)

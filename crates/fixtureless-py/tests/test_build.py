"""Tasks built in Python (issue 23, item 3): from a dict of the task
file's tables, from a polygon (numpy, lists, __geo_interface__), back to
TOML; holes in the cross-section."""

import math

import numpy as np
import pytest

import fixtureless as fx


def square(c, h):
    return [[c[0] - h, c[1] - h], [c[0] + h, c[1] - h], [c[0] + h, c[1] + h], [c[0] - h, c[1] + h]]


class GeoPolygon:
    """What shapely's Polygon gives: a closed exterior (here clockwise)
    and closed interiors."""

    def __init__(self, exterior, interiors):
        self.__geo_interface__ = {
            "type": "Polygon",
            "coordinates": [tuple(map(tuple, exterior + exterior[:1]))]
            + [tuple(map(tuple, r + r[:1])) for r in interiors],
        }


def test_from_polygon_takes_numpy_and_makes_every_face_a_pusher():
    task = fx.Task.from_polygon(np.array(square([0, 0], 20)), fingers=5, friction=0.5,
                                start=[0, 0, 0], goal=[5, 5, 0])
    assert task.pushers == ["face-0", "face-1", "face-2", "face-3"]
    plan = fx.plan(task, seed=1)
    assert plan.solved and fx.verify(task, plan) == []


def test_from_polygon_takes_a_geo_interface_with_holes_and_turns_it_counter_clockwise():
    outline = list(reversed(square([0, 0], 30)))  # clockwise, as shapely may give it
    geo = GeoPolygon(outline, [square([-15, 0], 6)])
    task = fx.Task.from_polygon(geo, fingers={"radius": 5, "friction": 0.8, "grasp_force": 15},
                                friction=0.5, mass=0.1, thickness=5, start=[-10, 0, 0], goal=[0, -15, 0])
    d = task.check()
    assert len(d["object"]["holes"]) == 1
    assert d["object"]["area"] == pytest.approx(3600 - 144)
    # The centre of mass moves away from the hole.
    assert d["object"]["center_of_mass"][0] > 0


def test_a_start_over_a_hole_is_a_task_error_naming_the_start():
    with pytest.raises(fx.TaskError) as e:
        fx.Task.from_polygon(square([0, 0], 30), holes=[square([0, 0], 6)], fingers=5, friction=0.5,
                             start=[0, 0, 0], goal=[20, 0, 0])
    assert e.value.field == "task.start" and "over hole 0" in e.value.problem


def test_from_dict_is_the_task_file_and_names_the_field():
    d = {
        "name": "sq",
        "object": {"polygon": square([0, 0], 20)},
        "fingers": {"radius": 5},
        "auto_pushers": {"edges": True, "friction": 0.5},
        "task": {"start": [0, 0, 0], "goal": [5, 5, 0]},
    }
    task = fx.Task.from_dict(d)
    assert task.pushers == ["face-0", "face-1", "face-2", "face-3"]
    bad = dict(d, fingers={"radius": 5, "frition": 0.8})
    with pytest.raises(fx.TaskError) as e:
        fx.Task.from_dict(bad)
    assert e.value.field.startswith("fingers") and "frition" in e.value.problem
    with pytest.raises(fx.TaskError) as e:
        fx.Task.from_dict(dict(d, object={"polygon": square([0, 0], 20), "mass": None}))
    assert e.value.field == "object.mass"


def test_to_toml_round_trips_with_the_goal_put_in(tasks):
    task = fx.Task.load(tasks / "t-shape.toml")
    assert fx.Task.from_toml(task.to_toml(), name=task.source) == task
    moved = task.with_goal([20, 10, 0])
    again = fx.Task.from_toml(moved.to_toml())
    np.testing.assert_allclose(again.goal, [20, 10, 0])
    built = fx.Task.from_polygon(square([0, 0], 20), fingers=5, friction=0.5, start=[0, 0, 0], goal=[5, 5, 0])
    assert fx.Task.from_toml(built.to_toml()).pushers == built.pushers


def test_bad_polygon_arguments_say_what_is_wrong():
    with pytest.raises(ValueError, match="outline: expected \\(n, 2\\) points"):
        fx.Task.from_polygon(np.zeros((4, 3)), fingers=5, start=[0, 0, 0], goal=[1, 0, 0])
    with pytest.raises(ValueError, match="fingers"):
        fx.Task.from_polygon(square([0, 0], 20), start=[0, 0, 0], goal=[1, 0, 0])
    with pytest.raises(ValueError, match="goal"):
        fx.Task.from_polygon(square([0, 0], 20), fingers=5, start=[0, 0, 0])


def test_a_nut_with_its_bore_plans_with_the_pad_on_the_ring(tasks):
    task = fx.Task.load(tasks / "holes" / "hex-nut-bore.toml")
    plan = fx.plan(task, seed=1)
    assert plan.solved and fx.verify(task, plan) == []
    # Every pose's pad is on the ring: farther than the pad radius from
    # the bore's centre plus its radius.
    for q in plan.poses:
        c, s = math.cos(math.radians(q[2])), math.sin(math.radians(q[2]))
        p = (-(c * q[0] - s * q[1]), -(s * q[0] + c * q[1]))
        assert math.hypot(*p) >= 6.0 + 3.5 - 1e-6


def _extruded_stl(path, outline, holes, t):
    """A binary STL of `outline` less `holes` extruded along y: the walls
    and, for the caps, vertical slabs (trapezoids) between the rings."""
    import struct

    rings = [outline] + holes
    tris = []
    for k, r in enumerate(rings):
        area = sum(r[i][0] * r[(i + 1) % len(r)][1] - r[(i + 1) % len(r)][0] * r[i][1] for i in range(len(r)))
        if (area > 0) != (k == 0):
            r = r[::-1]
        for i in range(len(r)):
            (px, pz), (qx, qz) = r[i], r[(i + 1) % len(r)]
            tris.append([(px, -t / 2, pz), (qx, t / 2, qz), (qx, -t / 2, qz)])
            tris.append([(px, -t / 2, pz), (px, t / 2, pz), (qx, t / 2, qz)])
    edges = [(r[i], r[(i + 1) % len(r)]) for r in rings for i in range(len(r))]
    xs = sorted({p[0] for r in rings for p in r})
    for x0, x1 in zip(xs, xs[1:]):
        xm = 0.5 * (x0 + x1)
        spans = sorted(
            (a[1] + (b[1] - a[1]) * (xm - a[0]) / (b[0] - a[0]),
             a[1] + (b[1] - a[1]) * (x0 - a[0]) / (b[0] - a[0]),
             a[1] + (b[1] - a[1]) * (x1 - a[0]) / (b[0] - a[0]))
            for a, b in edges if min(a[0], b[0]) <= x0 and max(a[0], b[0]) >= x1 and a[0] != b[0])
        for (_, b0, b1), (_, t0, t1) in zip(spans[0::2], spans[1::2]):
            q = [(x0, b0), (x1, b1), (x1, t1), (x0, t0)]
            for i in (1, 2):
                a, b, c = q[0], q[i], q[i + 1]
                tris.append([(a[0], -t / 2, a[1]), (b[0], -t / 2, b[1]), (c[0], -t / 2, c[1])])
                tris.append([(a[0], t / 2, a[1]), (c[0], t / 2, c[1]), (b[0], t / 2, b[1])])
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(tris)))
        for tri in tris:
            f.write(struct.pack("<3f", 0, 0, 0))
            for v in tri:
                f.write(struct.pack("<3f", *v))
            f.write(b"\0\0")


def test_import_part_slices_a_mesh_into_a_task(tmp_path):
    hole = [[10 + 4 * math.cos(a), 4 * math.sin(a)] for a in np.linspace(0, 2 * math.pi, 24, endpoint=False)]
    _extruded_stl(tmp_path / "plate.stl", square([0, 0], 25), [hole], 8.0)
    task = fx.import_part(tmp_path / "plate.stl", normal=[0, 1, 0], point=[0, 0, 0])
    d = task.check()
    assert len(d["object"]["holes"]) == 1 and d["object"]["thickness"] == pytest.approx(8.0)
    assert "Imported by `fixtureless import`" in task.to_toml()
    with pytest.raises(fx.TaskError) as e:
        fx.import_part(tmp_path / "plate.stl", normal=[0, 1, 0], point=[0, 40, 0])
    assert "misses the part" in e.value.problem


def test_import_part_reads_an_svg_drawing(tmp_path):
    (tmp_path / "washer.svg").write_text(
        '<svg xmlns="http://www.w3.org/2000/svg" width="40mm" height="40mm" viewBox="0 0 40 40">'
        '<path d="M 0 20 A 20 20 0 1 0 40 20 A 20 20 0 1 0 0 20 Z M 14 20 A 6 6 0 1 0 26 20 A 6 6 0 1 0 14 20 Z"/>'
        "</svg>")
    task = fx.import_part(tmp_path / "washer.svg", thickness=3, tolerance=0.01)
    d = task.check()
    assert d["object"]["area"] == pytest.approx(math.pi * (400 - 36), rel=1e-3)
    assert d["object"]["thickness"] == 3 and len(d["object"]["holes"]) == 1


def _dxf_circle(x, y, r):
    return f"0\nCIRCLE\n8\n0\n10\n{x}\n20\n{y}\n30\n0\n40\n{r}\n"


def test_import_part_reads_a_dxf_drawing_in_the_units_asked(tmp_path):
    # The simplest DXF an exporter writes: no header, so no units (mm).
    path = tmp_path / "washer.dxf"
    path.write_text("0\nSECTION\n2\nENTITIES\n" + _dxf_circle(20, 20, 20)
                    + _dxf_circle(20, 20, 6) + "0\nENDSEC\n0\nEOF\n")
    d = fx.import_part(path, thickness=3).check()
    assert d["object"]["area"] == pytest.approx(math.pi * (400 - 36), rel=1e-3)
    assert len(d["object"]["holes"]) == 1
    d = fx.import_part(path, thickness=3, units="cm").check()
    assert d["object"]["area"] == pytest.approx(100 * math.pi * (400 - 36), rel=1e-3)
    with pytest.raises(ValueError, match="units"):
        fx.import_part(path, units="furlong")
    (tmp_path / "open.dxf").write_text(
        "0\nSECTION\n2\nENTITIES\n0\nLINE\n8\n0\n10\n0\n20\n0\n30\n0\n11\n5\n21\n0\n31\n0\n0\nENDSEC\n0\nEOF\n")
    with pytest.raises(fx.TaskError) as e:
        fx.import_part(tmp_path / "open.dxf")
    assert "no closed loop" in e.value.problem

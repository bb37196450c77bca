"""The MJCF scene of a task (SI units: metres, kilograms, newtons).

World: x right, z up, the grasp plane XZ. A rotation θ about +y maps x to
(cos θ, 0, −sin θ), which is the project's θ_y convention, so poses map one
to one: (x, z, θ) ↦ pos (x, 0, z), quat (cos θ/2, 0, sin θ/2, 0).

What makes the contacts trustworthy here (each measured while setting this
up): stiff object-ledge contacts (solref 1 ms, solimp 0.999/0.9999: at 0.99 a 30 N grasp tilted and crept the rectangle 0.2 mm), elliptic cones,
impratio 100 (10 let the object creep 1.4 mm under a 30 N grasp), noslip iterations and a 0.2 ms timestep; pad contacts
nearly as stiff (solref 1 ms, solimp 0.99/0.999: at 0.9/0.95 the regularised
friction of pads sliding over the part crept parts that the planner's
rigid model holds 0.2-0.8 mm along the ledge in long turns in the grasp,
tests/test_pad_contacts.py); pads as large spheres tangent to the pad face so
the contact sits at the pad centre; torsional friction (condim 4, third
coefficient c·r·μ_c) gives the patch its limit surface; the pads ride on a
dynamic, gravity-compensated palm welded to the mocap target (pads fixed
directly to a mocap body drag nothing).
"""

from __future__ import annotations

import math

from .geometry import area, convex_pieces, diameter, slab_pieces
from .task import Task, polar_moment_per_area

MM = 1e-3
PAD_SPHERE = 0.2  # m: a large sphere tangent to the pad face
FINGER_THICKNESS = 0.005  # m along y: the finger plates behind the pads
LEDGE_DEPTH = 0.02  # m below the ledge top
TIMESTEP = 2e-4


def quat_y(theta):
    return (math.cos(theta / 2), 0.0, math.sin(theta / 2), 0.0)


def _fmt(v):
    return " ".join(f"{x:.9g}" for x in v)


def features_of(motion):
    """The features of a motion file: its `features` list, or the one
    `feature` that earlier versions wrote."""
    return motion.get("features") or [motion["feature"]]


def feature_geom(k):
    """The name of feature `k`'s box in the scene (the first is `ledge`, as
    in a scene of one feature)."""
    return "ledge" if k == 0 else f"ledge_{k}"


def build(task: Task, feature, object_pose, gripper_pose, mass=None, grasp_force=None,
          finger_friction=None, ledge_friction=0.5, visual=False):
    """MJCF text for the task with the object at `object_pose` and the
    gripper at `gripper_pose` (world, mm and radians).

    `feature` is one feature (a dict of the motion file's `feature`) or a
    list of them (its `features`): each is a box `feature_geom(k)` as tall
    as its `height` (else a 20 mm slab: what matters is its top), its
    contact pairs with the object starting at its own friction (the low end
    of `friction`, else `ledge_friction`).

    When the feature is at least as deep (`feature["depth"]`, mm along y)
    as the object is thick, the fingers cannot pass beside it: the ledge is
    that deep, and each finger is a plate of the pad's width reaching up the
    gripper's +z for the object's diameter (as the planner models it) that
    collides with the ledge (pairs `finger_l`, `finger_r`). Otherwise the
    fingers have no collision geometry: they pass beside the ledge.

    The pads' contact spheres are in geom group 3 (a renderer hides it);
    with `visual`, the pads are also drawn as disks and the fingers as
    plates, visual only (no contacts, no mass: the bodies' inertials are
    explicit), for a video."""
    mass = task.mass if mass is None else mass
    mu_c = task.finger_friction if finger_friction is None else finger_friction
    t = task.thickness * MM
    # With holes, vertical slabs cut into trapezoids (the holes left out);
    # without, ear clipping merged into few convex pieces.
    holes = task.holes or []
    pieces = slab_pieces(task.polygon, holes) if holes else convex_pieces(task.polygon)
    meshes = []
    for k, piece in enumerate(pieces):
        if area(piece) <= 0:
            raise ValueError("a convex piece has no area")
        verts = []
        for x, z in piece:
            verts += [x * MM, -t / 2, z * MM, x * MM, t / 2, z * MM]
        meshes.append(f'<mesh name="piece{k}" vertex="{_fmt(verts)}"/>')
    cx, cz = task.center_of_mass
    iyy = mass * polar_moment_per_area(task.polygon, (cx, cz), holes) * MM * MM
    inertia = max(iyy, 1e-9)
    torsion = task.pressure_constant * task.pad_radius * MM * mu_c
    features = feature if isinstance(feature, list) else [feature]
    boxes = []
    blocked_any = False
    for k, f in enumerate(features):
        # The kind decides the geom; a ledge is a box (files before kinds
        # had only ledges).
        kind = f.get("kind", "ledge")
        if kind != "ledge":
            raise ValueError(f"feature {k}: the scene has no geom for a {kind!r} (this version knows: ledge)")
        fx, fz = f["position"]
        w = f["width"] * MM
        # As tall as the task says (`[feature] height`), else a 20 mm slab.
        ledge_h = f["height"] * MM if f.get("height") else LEDGE_DEPTH
        depth = f.get("depth")
        blocked = depth is not None and depth >= task.thickness
        blocked_any = blocked_any or blocked
        half_y = depth * MM / 2 if blocked else 0.05
        boxes.append(
            f'    <geom name="{feature_geom(k)}" type="box" pos="{fx * MM} 0 {fz * MM - ledge_h / 2:.9g}" '
            f'size="{w / 2} {half_y:.9g} {ledge_h / 2:.9g}" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>')
    blocked = blocked_any
    ox, oz, oth = object_pose
    gx, gz, gth = gripper_pose
    geoms = "\n".join(
        f'      <geom name="obj{k}" type="mesh" mesh="piece{k}" contype="0" conaffinity="0" rgba="0.75 0.8 0.88 1"/>'
        for k in range(len(pieces))
    )
    pairs = []
    for k in range(len(pieces)):
        for fk, f in enumerate(features):
            mu = (f.get("friction") or [ledge_friction])[0]
            name = f"ledge{k}" if fk == 0 else f"ledge_{fk}_{k}"
            pairs.append(
                f'    <pair name="{name}" geom1="obj{k}" geom2="{feature_geom(fk)}" condim="3" '
                f'friction="{mu} {mu} 0.001 0.0001 0.0001" '
                'solref="0.001 1" solimp="0.999 0.9999 0.0001"/>'
            )
        for side in ("l", "r"):
            pairs.append(
                f'    <pair name="pad{side}{k}" geom1="obj{k}" geom2="pad_{side}" condim="4" '
                f'friction="{mu_c} {mu_c} {torsion:.9g} 0.0001 0.0001" '
                'solref="0.001 1" solimp="0.99 0.999 0.0001"/>'
            )
    for fk, f in enumerate(features):
        if f.get("depth") is None or f["depth"] < task.thickness:
            continue
        for side in ("l", "r"):
            name = f"finger_{side}" if fk == 0 else f"finger_{side}_{fk}"
            pairs.append(
                f'    <pair name="{name}" geom1="finger_{side}" geom2="{feature_geom(fk)}" condim="3" '
                'friction="0.5 0.5 0.001 0.0001 0.0001"/>'
            )
    reach = diameter(task.polygon) * MM
    pr = task.pad_radius * MM
    plate = {
        side: (f'\n        <geom name="finger_{side}" type="box" size="{pr:.9g} {FINGER_THICKNESS / 2:.9g} {reach / 2:.9g}" '
               f'pos="0 {sign * (t / 2 + FINGER_THICKNESS / 2):.9g} {reach / 2:.9g}" contype="0" conaffinity="0" '
               'rgba="0.45 0.45 0.45 0.4"/>' if blocked else "")
        for side, sign in (("l", 1), ("r", -1))
    }
    if visual:
        for side, sign in (("l", 1), ("r", -1)):
            y = sign * (t / 2 + 0.0015)
            plate[side] += (
                f'\n        <geom name="pad_disk_{side}" type="cylinder" size="{pr:.9g} 0.0015" pos="0 {y:.9g} 0" '
                'euler="1.5707963 0 0" contype="0" conaffinity="0" rgba="0.17 0.63 0.17 1"/>'
            )
            if not blocked:
                plate[side] += (
                    f'\n        <geom name="finger_plate_{side}" type="box" size="{pr:.9g} {FINGER_THICKNESS / 2:.9g} '
                    f'{reach / 2:.9g}" pos="0 {sign * (t / 2 + 0.003 + FINGER_THICKNESS / 2):.9g} {reach / 2:.9g}" '
                    'contype="0" conaffinity="0" rgba="0.45 0.45 0.45 0.35"/>'
                )
    r = PAD_SPHERE
    looks = ""
    if visual:
        looks = (
            '\n  <visual><headlight ambient="0.55 0.55 0.55" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/></visual>'
        )
        meshes.append('<texture type="skybox" builtin="gradient" rgb1="1 1 1" rgb2="0.86 0.89 0.93" width="32" height="32"/>')
    return f"""<mujoco model="fixtureless {task.name}">{looks}
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{TIMESTEP}" gravity="0 0 -9.81" cone="elliptic" impratio="100"
          noslip_iterations="20" integrator="implicitfast">
    <flag multiccd="enable"/>
  </option>
  <asset>
    {chr(10).join('    ' + m for m in meshes).strip()}
  </asset>
  <worldbody>
{chr(10).join(boxes)}
    <body name="target" mocap="true" pos="{gx * MM} 0 {gz * MM}" quat="{_fmt(quat_y(gth))}"/>
    <body name="palm" pos="{gx * MM} 0 {gz * MM}" quat="{_fmt(quat_y(gth))}" gravcomp="1">
      <freejoint name="palm"/>
      <inertial pos="0 0 0" mass="1.0" diaginertia="0.002 0.002 0.002"/>
      <body name="finger_l" pos="0 0 0" gravcomp="1">
        <joint name="slide_l" type="slide" axis="0 1 0" range="-0.02 0.02" damping="5"/>
        <inertial pos="0 {t / 2 + 0.01} 0" mass="0.02" diaginertia="1e-5 1e-5 1e-5"/>
        <geom name="pad_l" type="sphere" size="{r}" pos="0 {t / 2 + r} 0" contype="0" conaffinity="0" group="3" rgba="0.2 0.7 0.2 0.5"/>{plate["l"]}
      </body>
      <body name="finger_r" pos="0 0 0" gravcomp="1">
        <joint name="slide_r" type="slide" axis="0 1 0" range="-0.02 0.02" damping="5"/>
        <inertial pos="0 {-t / 2 - 0.01} 0" mass="0.02" diaginertia="1e-5 1e-5 1e-5"/>
        <geom name="pad_r" type="sphere" size="{r}" pos="0 {-t / 2 - r} 0" contype="0" conaffinity="0" group="3" rgba="0.2 0.7 0.2 0.5"/>{plate["r"]}
      </body>
    </body>
    <body name="object" pos="{ox * MM} 0 {oz * MM}" quat="{_fmt(quat_y(oth))}">
      <joint name="obj_x" type="slide" axis="1 0 0"/>
      <joint name="obj_z" type="slide" axis="0 0 1"/>
      <joint name="obj_th" type="hinge" axis="0 1 0"/>
      <inertial pos="{cx * MM} 0 {cz * MM}" mass="{mass}" diaginertia="{inertia} {inertia} {inertia}"/>
{geoms}
    </body>
  </worldbody>
  <contact>
{chr(10).join(pairs)}
  </contact>
  <equality>
    <weld body1="target" body2="palm" solref="0.002 1" solimp="0.99 0.99 0.0001"/>
  </equality>
  <actuator>
    <motor name="squeeze_l" joint="slide_l" gear="1"/>
    <motor name="squeeze_r" joint="slide_r" gear="1"/>
  </actuator>
</mujoco>
"""

"""The parts of a fixtureless task the simulation needs.

The simulation does not parse task files itself: it reads the validated,
resolved task that ``fixtureless check TASK --json`` prints (every default
filled in, the centre of mass and the pushers as the planner uses them), so
there is one task format and one set of defaults. ``load`` accepts either
that JSON or a task file, which the ``fixtureless`` Python package (the
bindings, ``pip install ./crates/fixtureless-py``) reads and resolves.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass


class TaskError(ValueError):
    """A task the simulation cannot use; the message names the file and the
    field. ``field`` holds the field (empty for a file-level problem)."""

    def __init__(self, source, field, problem):
        self.source, self.field, self.problem = str(source), field, problem
        super().__init__(f"{source}: {field}: {problem}" if field else f"{source}: {problem}")


@dataclass
class Pusher:
    name: str
    contacts: list
    friction: float = 0.0


@dataclass
class Task:
    name: str
    polygon: list
    thickness: float  # mm
    mass: float  # kg
    center_of_mass: tuple  # mm, object frame
    pad_radius: float  # mm
    pressure_constant: float
    finger_friction: float
    grasp_force: float  # N
    pushers: dict
    goal: tuple  # (x mm, z mm, theta deg)
    # The [uncertainty] ranges given ("mass", "grasp_force",
    # "finger_friction": [low, high]), as `check --json` resolves them.
    uncertainty: dict = None
    # `[task] goal_region` ({"x", "z", "theta": [min, max]}, mm and deg):
    # any pose of it will do; `goal` is then the pose planned towards.
    goal_region: dict = None
    # `[object] holes`: each a list of (x, z), counter-clockwise.
    holes: list = None

    def goal_offset(self, x, z, theta_deg):
        """How far the pose (mm, mm, deg) is from the goal: the position
        (mm) and angle (deg) distances to the goal pose, or to the goal
        region's box."""
        wrap = lambda a: (a + 180.0) % 360.0 - 180.0
        if self.goal_region is None:
            return math.hypot(x - self.goal[0], z - self.goal[1]), abs(wrap(theta_deg - self.goal[2]))
        r = self.goal_region
        out = lambda v, lo_hi: max(lo_hi[0] - v, v - lo_hi[1], 0.0)
        mid, half = 0.5 * (r["theta"][0] + r["theta"][1]), 0.5 * (r["theta"][1] - r["theta"][0])
        return (math.hypot(out(x, r["x"]), out(z, r["z"])),
                max(abs(wrap(theta_deg - mid)) - half, 0.0))


def resolve(path):
    """The resolved task of a task file, as ``fixtureless check --json``
    prints it (a dict), by the ``fixtureless`` bindings."""
    try:
        import fixtureless
    except ImportError:
        raise TaskError(path, "", "the fixtureless Python package is needed to read task files: "
                        "pip install ./crates/fixtureless-py (or pass the JSON of "
                        "`fixtureless check TASK --json`)") from None
    try:
        return fixtureless.Task.load(path).check()
    except fixtureless.TaskError as e:
        raise TaskError(e.file or path, e.field, e.problem) from None


def from_resolved(d, source):
    """The simulation's task from a resolved task (a dict); a value the
    simulation needs and the task lacks is an error naming its field."""

    def need(section, key):
        v = d.get(section, {}).get(key)
        if v is None:
            raise TaskError(source, f"{section}.{key}", "is required by the simulation")
        return v

    try:
        pushers = {p["name"]: Pusher(p["name"], [tuple(map(float, c)) for c in p["contacts"]],
                                     float(p["friction"])) for p in d["pushers"]}
        obj = d["object"]
        return Task(
            name=d["name"],
            polygon=[tuple(map(float, p)) for p in obj["polygon"]],
            thickness=float(need("object", "thickness")),
            mass=float(need("object", "mass")),
            center_of_mass=tuple(map(float, obj["center_of_mass"])),
            pad_radius=float(need("fingers", "radius")),
            pressure_constant=float(need("fingers", "pressure_constant")),
            finger_friction=float(need("fingers", "friction")),
            grasp_force=float(need("fingers", "grasp_force")),
            pushers=pushers,
            goal=tuple(map(float, d["goal"])),
            uncertainty={k: tuple(map(float, v)) for k, v in d.get("uncertainty", {}).items()
                         if k in ("mass", "grasp_force", "finger_friction")},
            goal_region=({k: tuple(map(float, d["goal_region"][k])) for k in ("x", "z", "theta")}
                         if d.get("goal_region") else None),
            holes=[[tuple(map(float, p)) for p in h] for h in obj.get("holes", [])],
        )
    except (KeyError, TypeError) as e:
        raise TaskError(source, "", f"not a resolved task (`fixtureless check --json`): missing {e}") from None


def load(path):
    """Reads a task: the JSON of ``fixtureless check TASK --json`` (a
    ``.json`` file), or a task file resolved by the ``fixtureless``
    bindings."""
    if str(path).endswith(".json"):
        try:
            with open(path) as f:
                d = json.load(f)
        except (OSError, ValueError) as e:
            raise TaskError(path, "", f"cannot read the resolved task: {e}") from None
    else:
        d = resolve(path)
    return from_resolved(d, path)


def _moments(poly, about):
    """(twice the signed area, 12 J) of a ring about `about`."""
    j = a = 0.0
    for i in range(len(poly)):
        x0, z0 = poly[i][0] - about[0], poly[i][1] - about[1]
        x1, z1 = poly[(i + 1) % len(poly)][0] - about[0], poly[(i + 1) % len(poly)][1] - about[1]
        c = x0 * z1 - x1 * z0
        a += c
        j += c * (x0 * x0 + x0 * x1 + x1 * x1 + z0 * z0 + z0 * z1 + z1 * z1)
    return a, j


def polar_moment_per_area(poly, about, holes=()):
    """J / A about point `about` (mm^2), of the polygon less its holes."""
    a, j = _moments(poly, about)
    for h in holes:
        ha, hj = _moments(h, about)
        a -= abs(ha)
        j -= abs(hj)
    return (j / 12.0) / (0.5 * a)


def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def rad(d):
    return d * math.pi / 180.0

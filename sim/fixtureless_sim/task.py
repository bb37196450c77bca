"""The parts of a fixtureless task file the simulation needs."""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass


@dataclass
class Pusher:
    name: str
    contacts: list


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


def _centroid(poly):
    a = cx = cz = 0.0
    for i in range(len(poly)):
        x0, z0 = poly[i]
        x1, z1 = poly[(i + 1) % len(poly)]
        c = x0 * z1 - x1 * z0
        a += c
        cx += (x0 + x1) * c
        cz += (z0 + z1) * c
    a *= 0.5
    return (cx / (6 * a), cz / (6 * a))


def load(path):
    """Reads a task file; a missing field the simulation needs is an error
    naming it."""
    with open(path, "rb") as f:
        raw = tomllib.load(f)

    def need(section, key):
        try:
            return raw[section][key]
        except KeyError:
            raise SystemExit(f"{path}: {section}.{key}: is required by the simulation") from None

    poly = [tuple(map(float, p)) for p in need("object", "polygon")]
    com = raw["object"].get("center_of_mass") or _centroid(poly)
    pushers = {}
    for p in raw.get("pusher", []):
        if "a" in p:
            pushers[p["name"]] = Pusher(p["name"], [tuple(p["a"]), tuple(p["b"])])
        else:
            pushers[p["name"]] = Pusher(p["name"], [tuple(p["point"])])
    return Task(
        name=raw["name"],
        polygon=poly,
        thickness=float(need("object", "thickness")),
        mass=float(need("object", "mass")),
        center_of_mass=tuple(map(float, com)),
        pad_radius=float(need("fingers", "radius")),
        pressure_constant=float(raw["fingers"].get("pressure_constant", 0.6)),
        finger_friction=float(need("fingers", "friction")),
        grasp_force=float(need("fingers", "grasp_force")),
        pushers=pushers,
        goal=tuple(map(float, need("task", "goal"))),
    )


def polar_moment_per_area(poly, about):
    """J / A about point `about` (mm^2)."""
    j = a = 0.0
    for i in range(len(poly)):
        x0, z0 = poly[i][0] - about[0], poly[i][1] - about[1]
        x1, z1 = poly[(i + 1) % len(poly)][0] - about[0], poly[(i + 1) % len(poly)][1] - about[1]
        c = x0 * z1 - x1 * z0
        a += c
        j += c * (x0 * x0 + x0 * x1 + x1 * x1 + z0 * z0 + z0 * z1 + z1 * z1)
    return (j / 12.0) / (0.5 * a)


def pusher_friction(path):
    with open(path, "rb") as f:
        raw = tomllib.load(f)
    return {p["name"]: float(p["friction"]) for p in raw.get("pusher", [])}


def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def rad(d):
    return d * math.pi / 180.0

"""The task file's tables from Python data, for ``Task.from_polygon``:
points from numpy arrays, lists or anything with ``__geo_interface__`` (a
shapely Polygon), the outline turned counter-clockwise, the holes taken
as they come (either orientation). The dict is then validated by
``Task.from_dict`` exactly as a task file is."""

from __future__ import annotations

from typing import Any, Dict, List, Optional


def _ring(obj: Any, what: str) -> List[List[float]]:
    """A ring of points ``[[x, z], ...]`` (a closing repeat dropped)."""
    try:
        import numpy as np

        a = np.asarray(obj, dtype=float)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{what}: expected (n, 2) points: {e}") from None
    if a.ndim != 2 or a.shape[1] != 2:
        raise ValueError(f"{what}: expected (n, 2) points, got an array of shape {a.shape}")
    pts = a.tolist()
    if len(pts) > 1 and pts[0] == pts[-1]:
        pts = pts[:-1]
    return pts


def _signed_area(pts: List[List[float]]) -> float:
    n = len(pts)
    return 0.5 * sum(pts[i][0] * pts[(i + 1) % n][1] - pts[(i + 1) % n][0] * pts[i][1] for i in range(n))


def _outline_and_holes(outline: Any, holes: Optional[Any]):
    geo = getattr(outline, "__geo_interface__", None)
    if geo is not None:
        if geo.get("type") != "Polygon":
            raise ValueError(f"outline: a {geo.get('type')} is not a Polygon (give one polygon; a MultiPolygon is several parts)")
        rings = geo["coordinates"]
        if holes is not None:
            raise ValueError("holes: the polygon's interiors are its holes; give no holes with a __geo_interface__ outline")
        outer = _ring(rings[0], "outline")
        inner = [_ring(r, f"holes[{k}]") for k, r in enumerate(rings[1:])]
    else:
        outer = _ring(outline, "outline")
        inner = [] if holes is None else [_ring(h, f"holes[{k}]") for k, h in enumerate(holes)]
    if _signed_area(outer) < 0:
        outer.reverse()
    return outer, inner


def task_dict(
    outline: Any,
    holes: Optional[Any] = None,
    *,
    start=None,
    goal=None,
    goal_region=None,
    fingers=None,
    pushers="auto",
    friction=None,
    mass=None,
    thickness=None,
    center_of_mass=None,
    features=None,
    planner=None,
    name: str = "polygon",
) -> Dict[str, Any]:
    """The task file's tables for a polygon (see ``Task.from_polygon``)."""
    outer, inner = _outline_and_holes(outline, holes)
    obj: Dict[str, Any] = {"polygon": outer}
    if inner:
        obj["holes"] = inner
    for key, v in (("mass", mass), ("thickness", thickness), ("center_of_mass", center_of_mass)):
        if v is not None:
            obj[key] = [float(x) for x in v] if key == "center_of_mass" else float(v)
    if fingers is None:
        raise ValueError("fingers: give the pad radius (mm) or a dict of [fingers] (radius, friction, grasp_force)")
    fing = dict(fingers) if isinstance(fingers, dict) else {"radius": float(fingers)}
    if start is None:
        raise ValueError("start: give the start pose [x mm, z mm, theta deg]")
    if (goal is None) == (goal_region is None):
        raise ValueError("goal: give exactly one of goal [x mm, z mm, theta deg] and goal_region")
    task: Dict[str, Any] = {"start": [float(x) for x in start]}
    if goal is not None:
        task["goal"] = [float(x) for x in goal]
    else:
        task["goal_region"] = {k: [float(x) for x in goal_region[k]] for k in goal_region}
    d: Dict[str, Any] = {"name": name, "object": obj, "fingers": fing, "task": task}
    if pushers == "auto":
        auto: Dict[str, Any] = {"edges": True}
        if friction is not None:
            auto["friction"] = friction
        d["auto_pushers"] = auto
    elif isinstance(pushers, str):
        raise ValueError(f"pushers: {pushers!r} is not \"auto\" or a list of [[pusher]] dicts")
    else:
        d["pusher"] = [dict(p) for p in pushers]
        if friction is not None:
            for p in d["pusher"]:
                p.setdefault("friction", friction)
    if features is not None:
        d["feature"] = [dict(f) for f in features] if isinstance(features, (list, tuple)) else dict(features)
    if planner is not None:
        d["planner"] = dict(planner)
    return d

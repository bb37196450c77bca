"""`fixtureless.atlas`: the regrasp atlas (what `fixtureless map` writes)."""

from typing import Any, Dict, Optional, Tuple

import numpy as np

from . import _fixtureless

Range = Tuple[float, float, int]


def switches_of(result: Dict[str, Any]) -> np.ndarray:
    """The pusher switches of every cell as an array ``(nx, nz, nθ)``, NaN
    where the cell is not solved (cells are x-major, then z, then θ)."""
    axes = result["axes"]
    shape = (len(axes["x"]), len(axes["z"]), len(axes["theta"]))
    out = np.full(shape[0] * shape[1] * shape[2], np.nan)
    if len(result["cells"]) == out.size:
        for k, c in enumerate(result["cells"]):
            if c["status"] == "solved":
                out[k] = c["pusher_switches"]
    return out.reshape(shape)


def atlas(
    task: "_fixtureless.Task",
    x: Range,
    z: Range,
    theta: Optional[Range] = None,
    seeds: int = 1,
    threads: Optional[int] = None,
    time_limit: Optional[float] = None,
    regions: bool = False,
    **planner_settings: Any,
) -> Dict[str, Any]:
    """Plans from the task's start to every goal of a grid, in parallel
    (the GIL released), keeping per cell the best plan over seeds
    ``1..=seeds`` (fewest switches, then lowest cost, then lowest seed).

    ``x``, ``z`` and ``theta`` are ``(min, max, n)``: ``n`` values from
    ``min`` to ``max`` inclusive, in mm, mm and degrees (``theta`` defaults
    to the task goal's angle). Returns the content of ``atlas.json`` (as
    ``fixtureless map`` writes it) plus ``"switches"``, an array
    ``(nx, nz, nθ)`` with NaN where not solved. A goal where the pad does
    not fit is a cell with status ``invalid-goal``; Ctrl-C stops the map.
    With ``regions=True`` each cell is the goal region around its goal
    (half a grid step on each side, as ``fixtureless map --regions``): any
    pose in it will do, and each cell records its ``"goal_region"``.
    """
    result = _fixtureless._atlas(
        task,
        tuple(x),
        tuple(z),
        None if theta is None else tuple(theta),
        seeds=seeds,
        threads=threads,
        time_limit=time_limit,
        regions=regions,
        **planner_settings,
    )
    result["switches"] = switches_of(result)
    return result

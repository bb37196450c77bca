"""The regrasp atlas on a Ray cluster: ``fixtureless.ray.atlas`` splits the
grid into shards of consecutive cells, runs each as a Ray task on whatever
cluster ``ray.init()`` connects to (a laptop, or many machines), and merges
them into the result ``fixtureless.atlas`` gives.

Ray is an optional extra: ``pip install "./crates/fixtureless-py[ray]"``;
it is imported only here, and every machine of the cluster needs the
``fixtureless`` package installed.
"""

import time
from typing import Any, Dict, List, Optional, Tuple

from . import _fixtureless
from ._atlas import Range, switches_of


def _shard(
    task: "_fixtureless.Task",
    x: Range,
    z: Range,
    theta: Optional[Range],
    seeds: int,
    threads: Optional[int],
    time_limit: Optional[float],
    cells: Tuple[int, int],
    regions: bool,
    planner_settings: Dict[str, Any],
) -> Dict[str, Any]:
    return _fixtureless._atlas(
        task,
        tuple(x),
        tuple(z),
        None if theta is None else tuple(theta),
        seeds=seeds,
        threads=threads,
        time_limit=time_limit,
        cells=cells,
        regions=regions,
        **planner_settings,
    )


def _ranges(n: int, shards: int) -> List[Tuple[int, int]]:
    shards = max(1, min(shards, n))
    step, extra = divmod(n, shards)
    out, start = [], 0
    for k in range(shards):
        end = start + step + (1 if k < extra else 0)
        out.append((start, end))
        start = end
    return out


def atlas(
    task: "_fixtureless.Task",
    x: Range,
    z: Range,
    theta: Optional[Range] = None,
    seeds: int = 1,
    threads: Optional[int] = 1,
    time_limit: Optional[float] = None,
    shards: Optional[int] = None,
    regions: bool = False,
    **planner_settings: Any,
) -> Dict[str, Any]:
    """``fixtureless.atlas`` as Ray tasks: the same arguments, plus
    ``shards`` (default: 4 per CPU of the cluster, at most one per cell).
    Each shard is one Ray task of one CPU planning on ``threads`` threads
    (default 1). Starts a local Ray (``ray.init()``) if none is running.
    Returns the same content as ``fixtureless.atlas`` (timings aside;
    ``stats.threads`` is the sum over shards)."""
    import ray

    if not ray.is_initialized():
        ray.init()
    started = time.perf_counter()
    n = int(x[2]) * int(z[2]) * (1 if theta is None else int(theta[2]))
    if shards is None:
        shards = 4 * max(1, int(ray.cluster_resources().get("CPU", 1)))
    if shards < 1:
        raise ValueError(f"shards: must be at least 1, got {shards}")
    remote = ray.remote(num_cpus=1)(_shard)
    refs = [
        remote.remote(
            task, x, z, theta, seeds, threads, time_limit, r, regions, planner_settings
        )
        for r in _ranges(n, shards)
    ]
    parts = ray.get(refs)
    result = dict(parts[0])
    result["cells"] = [c for p in parts for c in p["cells"]]
    count = lambda s: sum(1 for c in result["cells"] if c["status"] == s)
    result["stats"] = {
        "cells": len(result["cells"]),
        "solved": count("solved"),
        "not_solved": count("not-solved"),
        "invalid": count("invalid-goal"),
        "wall_s": time.perf_counter() - started,
        "threads": sum(p["stats"]["threads"] for p in parts),
    }
    result["switches"] = switches_of(result)
    return result

"""`fixtureless.atlas` equals `fixtureless map`'s JSON; `fixtureless.ray.atlas`
on a local Ray equals `fixtureless.atlas`."""

import json
import os
import subprocess

import numpy as np
import pytest

import fixtureless as fx

GRID = dict(x=(0.0, 25.0, 6), z=(0.0, 17.5, 3))


def untimed(d: dict) -> dict:
    d = json.loads(json.dumps({k: v for k, v in d.items() if k != "switches"}))
    d["stats"]["wall_s"] = d["stats"]["threads"] = None
    for c in d["cells"]:
        c["plan_time_s"] = None
        if c["plan"] is not None:
            c["plan"]["stats"]["plan_time_s"] = None
    return d


def test_atlas_equals_the_clis_json(tasks, fixtureless_bin, tmp_path):
    task = fx.Task.load(tasks / "t-shape.toml")
    mine = fx.atlas(task, seeds=2, **GRID)
    out = tmp_path / "atlas.json"
    subprocess.run(
        [fixtureless_bin, "map", str(tasks / "t-shape.toml"), "--x", "0:25:6", "--z", "0:17.5:3",
         "--seeds", "2", "-o", str(out)],
        check=True,
        capture_output=True,
    )
    assert untimed(mine) == untimed(json.loads(out.read_text()))


def test_switches_array_matches_the_cells(tasks):
    task = fx.Task.load(tasks / "t-shape.toml")
    a = fx.atlas(task, theta=(0.0, 10.0, 2), max_iterations=2, **GRID)
    s = a["switches"]
    assert s.shape == (6, 3, 2)
    flat = s.reshape(-1)
    for k, c in enumerate(a["cells"]):
        if c["status"] == "solved":
            assert flat[k] == c["pusher_switches"]
        else:
            assert np.isnan(flat[k])
    statuses = {c["status"] for c in a["cells"]}
    assert statuses == {"solved", "not-solved", "invalid-goal"}
    # A shard is a slice of the cells.
    part = fx._fixtureless._atlas(task, GRID["x"], GRID["z"], (0.0, 10.0, 2), max_iterations=2, cells=(3, 9))
    assert untimed(part)["cells"] == untimed(a)["cells"][3:9]
    with pytest.raises(ValueError):
        fx._fixtureless._atlas(task, GRID["x"], GRID["z"], cells=(3, 99))
    with pytest.raises(ValueError):
        fx.atlas(task, x=(0.0, 1.0, 0), z=(0.0, 1.0, 2))


def test_ray_atlas_equals_atlas(tasks):
    try:
        import ray
    except ImportError:
        if os.environ.get("CI"):
            pytest.fail("Ray is required under CI (pip install './crates/fixtureless-py[ray]')")
        pytest.skip("Ray is not installed (pip install './crates/fixtureless-py[ray]')")
    import fixtureless.ray

    task = fx.Task.load(tasks / "t-shape.toml")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        spread = fixtureless.ray.atlas(task, seeds=2, shards=5, **GRID)
    finally:
        ray.shutdown()
    local = fx.atlas(task, seeds=2, **GRID)
    assert untimed(spread) == untimed(local)
    np.testing.assert_array_equal(spread["switches"], local["switches"])
    assert spread["stats"]["threads"] == 5


def test_regions_plan_each_cell_to_its_box(tasks):
    task = fx.Task.load(tasks / "t-shape.toml")
    grid = dict(x=(-30.0, 30.0, 5), z=(-20.0, 20.0, 5))
    points = fx.atlas(task, **grid)
    regions = fx.atlas(task, regions=True, **grid)
    assert regions["stats"]["solved"] > points["stats"]["solved"]
    for c in regions["cells"]:
        r = c["goal_region"]
        assert r["x"][0] <= c["goal"][0] <= r["x"][1]
        if c["status"] == "solved":
            cell = task.with_goal_region(**r)
            assert fx.verify(cell, fx.Plan.from_json(json.dumps(c["plan"]))) == []
    assert "goal_region" not in points["cells"][0]

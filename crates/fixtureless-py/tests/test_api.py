"""Every function of the Python API, on the built-in examples."""

import json
import pickle
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import fixtureless as fx


def t_shape(tasks):
    return fx.Task.load(tasks / "t-shape.toml")


def without_timing(text: str) -> dict:
    d = json.loads(text)
    d["stats"].pop("plan_time_s")
    return d


def test_task_attributes(tasks):
    task = t_shape(tasks)
    assert task.name == "t-shape"
    assert task.pushers == ["stem-bottom", "bar-left", "bar-right", "bar-top"]
    assert isinstance(task.start, np.ndarray) and task.start.shape == (3,)
    np.testing.assert_allclose(task.start, [0.0, 0.0, 0.0])
    np.testing.assert_allclose(task.goal, [25.0, 17.5, 0.0])
    assert set(task.usable_pushers) <= set(task.pushers)
    # The ledge: as wide as the longest pusher by default, no depth, no
    # floor, the other faces kept 1 mm off its sides.
    assert task.feature == {"kind": "ledge", "position": [0.0, 0.0], "width": 70.0,
                            "side_clearance": 1.0}


def test_the_ledge_is_the_tasks_and_the_motion_records_it(tasks):
    text = (tasks / "t-shape.toml").read_text().replace(
        "[task]", "[feature]\nheight = 30\nfriction = 0.45\n\n[task]")
    task = fx.Task.from_toml(text)
    assert task.feature == {"kind": "ledge", "position": [0.0, 0.0], "width": 70.0, "height": 30.0,
                            "friction": [0.45, 0.45], "side_clearance": 1.0}
    assert task.features == [task.feature]
    plan = fx.plan(task, seed=1)
    motion = fx.execute(task, plan)
    assert motion["feature"] == task.feature
    assert set(motion["on_feature"]) == {"ledge"}


def test_a_workcell_s_features_and_each_pusher_s_feature(tasks):
    task = fx.Task.load(tasks / "workcell" / "square-edge-block.toml")
    names = [f["name"] for f in task.features]
    assert names == ["table-edge", "block"]
    assert task.features[1]["height"] == 50.0 and task.features[0]["height"] == 40.0
    assert task.pusher_features == {"bottom@table-edge": "table-edge", "left@block": "block",
                                    "right@block": "block"}
    plan = fx.plan(task, seed=1)
    assert plan.solved
    motion = fx.execute(task, plan)
    pushing = {f for f, p in zip(motion["on_feature"], motion["phase"]) if p == "push"}
    assert pushing == {"table-edge", "block"}
    assert motion["features"] == task.features


def test_from_toml_equals_load(tasks):
    path = tasks / "t-shape.toml"
    a = fx.Task.from_toml(path.read_text(), name=str(path))
    b = fx.Task.load(path)
    assert a == b and hash(a) == hash(b)
    assert fx.Task.from_toml(path.read_text()).source == "<string>"


def test_check_is_the_clis_json(tasks, fixtureless_bin):
    task = t_shape(tasks)
    cli = subprocess.run(
        [fixtureless_bin, "check", str(tasks / "t-shape.toml"), "--json"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert task.check() == json.loads(cli.stdout)


def test_cone_shapes_and_balance(tasks):
    task = t_shape(tasks)
    c = task.cone([-5.0, 2.0, 10.0])
    assert c["finger_center"].shape == (2,)
    assert list(c["pushers"]) == task.pushers
    for name, entry in c["pushers"].items():
        g = entry["generators"]
        assert g.ndim == 2 and g.shape[1] == 3 and g.shape[0] >= 1, name
        np.testing.assert_allclose(np.linalg.norm(g, axis=1), 1.0)
        assert isinstance(entry["balanced"], bool)
    with pytest.raises(ValueError):
        task.cone([float("nan"), 0.0, 0.0])


def test_plan_attributes(tasks):
    task = t_shape(tasks)
    plan = fx.plan(task, seed=1)
    assert plan.solved and plan.status == "solved"
    assert plan.pusher_switches == 1 and plan.seed == 1
    # The T's bar and stem cannot each carry the pad alone: 1 is proven.
    assert plan.switch_lower_bound == 1
    # Every push keeps at least the default margin (a preferred one here).
    assert plan.cone_margin is not None and plan.cone_margin >= 0.05
    edge = fx.plan(task, seed=1, cone_margin=0.0, preferred_cone_margin=0.0)
    assert edge.cone_margin is None
    assert plan.cost == pytest.approx(2.0)
    n = len(plan.pushers)
    assert plan.poses.shape == (n + 1, 3) and plan.twists.shape == (n, 3)
    np.testing.assert_allclose(plan.poses[0], task.start)
    np.testing.assert_allclose(plan.poses[-1], task.goal, atol=0.5)
    assert set(plan.pushers) <= set(task.pushers)
    assert plan.closest is None


def test_to_json_is_the_clis_output_byte_for_byte_but_the_timing(tasks, fixtureless_bin):
    task = t_shape(tasks)
    for seed in (1, 2, 7):
        plan = fx.plan(task, seed=seed)
        cli = subprocess.run(
            [fixtureless_bin, "plan", str(tasks / "t-shape.toml"), "--seed", str(seed), "--json"],
            capture_output=True,
            text=True,
            check=True,
        )
        mine, theirs = plan.to_json(), cli.stdout
        # Byte for byte once the one timing line is masked.
        mask = lambda s: [l for l in s.splitlines() if '"plan_time_s"' not in l]
        assert mask(mine) == mask(theirs)
        assert mine.endswith("\n")


def test_plan_json_round_trip_and_pickle(tasks):
    task = t_shape(tasks)
    plan = fx.plan(task, seed=3)
    again = fx.Plan.from_json(plan.to_json(), task)
    assert again == plan
    assert pickle.loads(pickle.dumps(plan)) == plan
    assert pickle.loads(pickle.dumps(task)) == task
    # The unpickled plan still knows its task (its figure draws).
    assert pickle.loads(pickle.dumps(plan))._repr_svg_() is not None


def test_a_goal_is_planned_to_and_verified_against(tasks):
    task = t_shape(tasks)
    plan = fx.plan(task, seed=1, goal=[20.0, 15.0, 0.0])
    assert plan.solved
    np.testing.assert_allclose(plan.poses[-1], [20.0, 15.0, 0.0], atol=0.5)
    # Against the file's own goal it ends in the wrong place ...
    assert any("goal" in f for f in fx.verify(task, plan))
    # ... against the goal it was planned to it is certified.
    assert fx.verify(task.with_goal([20.0, 15.0, 0.0]), plan) == []
    assert pickle.loads(pickle.dumps(task.with_goal([20, 15, 0]))) == task.with_goal([20, 15, 0])


def test_verify_and_execute(tasks):
    task = t_shape(tasks)
    plan = fx.plan(task, seed=1)
    assert fx.verify(task, plan) == []
    m = fx.execute(task, plan)
    k = len(m["t"])
    assert k >= 2 and m["gripper"].shape == (k, 3) and m["object"].shape == (k, 3)
    assert len(m["phase"]) == k and len(m["pusher"]) == k
    assert set(m["phase"]) <= {"approach", "descend", "push", "lift", "turn"}
    assert np.all(np.diff(m["t"]) >= 0)
    assert m["task"] == "t-shape" and "width" in m["feature"]
    # One transfer per change of pusher after the approach, each carried by
    # the grasp with room to spare: the least grasp force is below the T's.
    tr = m["transfers"]
    assert [t["transfer"] for t in tr][0] == "approach"
    assert len(tr) == 1 + plan.pusher_switches
    for t in tr:
        assert t["holds"] is True and 0.0 < t["grasp_margin"] < 1.0
        assert abs(t["least_grasp_force"] - (1.0 - t["grasp_margin"]) * 15.0) < 1e-9


def test_a_tampered_plan_has_faults_and_does_not_execute(tasks):
    task = t_shape(tasks)
    d = json.loads(fx.plan(task, seed=1).to_json())
    d["steps"][0]["to"][0] += 5.0
    bad = fx.Plan.from_json(json.dumps(d))
    faults = fx.verify(task, bad)
    assert faults, "a moved pose must be a fault"
    with pytest.raises(fx.PlanError):
        fx.execute(task, bad)


def test_not_solved_is_a_status(tasks):
    task = t_shape(tasks)
    plan = fx.plan(task, seed=1, max_iterations=1, long_pushes=False)
    assert not plan.solved and plan.status == "iteration_budget_spent"
    assert plan.closest.shape == (3,)


def test_planner_keywords_override_and_are_validated(tasks):
    task = t_shape(tasks)
    a = fx.plan(task, seed=1, long_pushes=False)
    assert a.solved and a.iterations > 0
    with pytest.raises(fx.TaskError) as e:
        fx.plan(task, seed=1, stepp=1.0)
    assert e.value.field == "planner.stepp"
    with pytest.raises(fx.TaskError) as e:
        fx.plan(task, seed=1, step=-1.0)
    assert e.value.field == "planner.step" and "> 0" in e.value.problem
    with pytest.raises(fx.TaskError):
        fx.plan(task, seed=1, time_limit=float("nan"))


def test_plan_many_equals_separate_plan_calls(tasks):
    task = t_shape(tasks)
    goals = np.array([[25.0, 17.5, 0.0], [20.0, 15.0, 0.0], [45.0, 30.0, 0.0]])
    plans = fx.plan_many(task, goals=goals, seeds=[1, 2], threads=2)
    assert len(plans) == 3 and all(len(row) == 2 for row in plans)
    for g, row in zip(goals[:2], plans[:2]):
        for seed, p in zip([1, 2], row):
            one = fx.plan(task, seed=seed, goal=g)
            assert without_timing(p.to_json()) == without_timing(one.to_json())
    # The third goal puts the pad off the T: a status in its slot of the
    # batch (one bad goal does not void the others), an error from `plan`
    # (as from the CLI's --goal).
    assert plans[2][0].status == "invalid_goal"
    with pytest.raises(fx.TaskError, match="does not fit inside the object"):
        fx.plan(task, seed=1, goal=goals[2])
    assert fx.plan_many(task)[0][0].solved


def test_repr_svg_is_xml(tasks):
    task = t_shape(tasks)
    plan = fx.plan(task, seed=1)
    for svg in (plan._repr_svg_(), task._repr_svg_()):
        root = ET.fromstring(svg)
        assert root.tag.endswith("svg")
    assert fx.Plan.from_json(plan.to_json())._repr_svg_() is None
    assert "t-shape" in repr(task) and "solved" in repr(plan)


from hypothesis import given, settings, strategies as st

KNOWN = {
    "solved",
    "iteration_budget_spent",
    "time_budget_spent",
    "invalid_goal",
    "goal_unreachable",
}


@settings(derandomize=True, max_examples=25, deadline=None)
@given(
    x=st.floats(-10, 50),
    z=st.floats(-10, 40),
    theta=st.floats(-30, 30),
    seed=st.integers(1, 1000),
)
def test_any_goal_gives_a_status_and_solved_plans_are_certified(x, z, theta, seed):
    from pathlib import Path

    task = fx.Task.load(Path(__file__).resolve().parents[2] / "fixtureless" / "tasks" / "t-shape.toml")
    try:
        plan = fx.plan(task, seed=seed, goal=[x, z, theta], max_iterations=2000)
    except fx.TaskError as e:
        # A goal where the pad does not fit is invalid input, as from the
        # task file and the CLI's --goal.
        assert e.field == "goal" and "does not fit inside the object" in e.problem
        return
    assert plan.status in KNOWN
    if plan.solved:
        assert fx.verify(task.with_goal([x, z, theta]), plan) == []
        np.testing.assert_allclose(plan.poses[-1][:2], [x, z], atol=0.5)
    assert fx.Plan.from_json(plan.to_json()) == fx.Plan.from_json(plan.to_json())


def test_the_readme_example_runs_and_prints_a_solved_plan(capsys, monkeypatch):
    import os
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parents[3]
    readme = (root / "README.md").read_text()
    block = re.search(r"## Python.*?```python\n(.*?)```", readme, re.S).group(1)
    monkeypatch.chdir(root)
    exec(compile(block, "README.md", "exec"), {})
    out = capsys.readouterr().out
    assert out.startswith("solved 1 ")


def test_box_cones_plans_through_the_bindings(tasks):
    text = (tasks / "hard" / "l-bracket.toml").read_text() + (
        "\n[uncertainty]\nmass = [0.05, 0.15]\ngrasp_force = [15, 25]\nfinger_friction = [0.7, 0.9]\n"
    )
    task = fx.Task.from_toml(text, name="l-bracket.toml")
    assert fx.plan(task, seed=1).status == "goal_unreachable"
    plan = fx.plan(task, seed=1, propagation="box-cones")
    assert plan.solved and plan.propagation == "box-cones"
    assert json.loads(plan.to_json())["uncertainty"]["mass"] == [0.05, 0.15]
    assert fx.verify(task, plan) == []
    assert pickle.loads(pickle.dumps(plan)) == plan
    with pytest.raises(fx.TaskError) as e:
        fx.plan(fx.Task.load(tasks / "t-shape.toml"), propagation="box-cones")
    assert e.value.field == "uncertainty.mass"


def test_stop_and_objective_are_planner_keywords(tasks):
    task = fx.Task.load(tasks / "hard" / "polygon-24.toml")
    first = fx.plan(task, seed=1, stop="first", max_iterations=20000, time_limit=600.0)
    budget = fx.plan(task, seed=1, stop="budget", max_iterations=2000, time_limit=600.0)
    assert first.solved and budget.solved
    assert budget.pusher_switches <= first.pusher_switches
    fast = fx.plan(task, seed=1, objective="robot-time", max_iterations=20000, time_limit=600.0)
    assert fast.solved
    with pytest.raises(fx.TaskError):
        fx.plan(task, stop="sometime")


def test_a_goal_region_plans_to_any_pose_of_it(tasks):
    text = (tasks / "t-shape.toml").read_text().replace(
        "goal = [25, 17.5, 0]", "goal_region = { x = [20, 30], z = [15, 20], theta = [-10, 10] }")
    task = fx.Task.from_toml(text, name="t-region.toml")
    assert task.goal_region == {"x": (20.0, 30.0), "z": (15.0, 20.0), "theta": (-10.0, 10.0)}
    assert task.check()["goal_region"] == {"x": [20.0, 30.0], "z": [15.0, 20.0], "theta": [-10.0, 10.0]}
    plan = fx.plan(task, seed=1)
    assert plan.solved and fx.verify(task, plan) == []
    x, z, theta = plan.poses[-1]
    assert 20 - 0.5 <= x <= 30 + 0.5 and 15 - 0.5 <= z <= 20 + 0.5 and -10.5 <= theta <= 10.5
    assert fx.Task.from_toml((tasks / "t-shape.toml").read_text()).goal_region is None
    with pytest.raises(fx.TaskError) as e:
        fx.Task.from_toml(text.replace("theta = [-10, 10]", "theta = [10, -10]"))
    assert e.value.field == "task.goal_region.theta"


def test_a_goal_region_from_python(tasks):
    import pickle
    t = t_shape(tasks)
    region = {"x": (20.0, 30.0), "z": (-2.0, 20.0), "theta": (-10.0, 10.0)}
    plan = fx.plan(t, seed=1, goal_region=region)
    # Bar-left alone reaches this region; the T's goal needs a switch.
    assert plan.solved and plan.pusher_switches == 0
    assert fx.plan(t, seed=1).pusher_switches == 1
    r = t.with_goal_region(region["x"], region["z"], region["theta"])
    assert r.goal_region == region and t.goal_region is None
    assert fx.verify(r, plan) == [] and fx.verify(t, plan) != []
    assert pickle.loads(pickle.dumps(r)) == r and r != t
    with pytest.raises(fx.TaskError) as e:
        t.with_goal_region((30, 20), (0, 1), (0, 0))
    assert e.value.field == "goal_region.x"
    with pytest.raises(fx.TaskError) as e:
        t.with_goal_region((500, 600), (0, 1), (0, 0))
    assert e.value.field == "goal_region"
    with pytest.raises(ValueError, match="not both"):
        fx.plan(t, goal=[25, 17.5, 0], goal_region=region)
    with pytest.raises(ValueError, match="goal_region.z"):
        fx.plan(t, goal_region={"x": (0, 1), "z": "no", "theta": (0, 0)})

"""The limits (docs/task-format.md) hold on every Python path, the same as in the CLI and
the task file (issue 21): one check in the library, no false certificate,
no NaN, no silent out-of-range value."""

import json
import pickle
import time

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import fixtureless as fx


@pytest.fixture
def t():
    return fx.Task.load("t-shape")


def test_built_in_tasks_load_by_name_and_a_wrong_name_lists_them(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert fx.Task.load("t-shape").name == "t-shape"
    assert fx.Task.load("u-channel.toml").name == "u-channel"
    with pytest.raises(fx.TaskError) as e:
        fx.Task.load("t-shap")
    assert "no built-in task of that name" in e.value.problem
    assert "t-shape" in e.value.problem


@pytest.mark.parametrize(
    "goal, words",
    [
        ([0, 0, 1e300], "theta = 1e300° is outside ±3600°"),
        ([1e300, 0, 0], "x = 1e300 mm is outside ±1000000 mm"),
        ([0, float("nan"), 0], "z is not a finite number"),
        ([50, 50, 0], "does not fit inside the object"),
    ],
)
def test_a_goal_outside_the_limits_or_off_the_part_is_an_error_everywhere(t, goal, words):
    for call in (
        lambda: fx.plan(t, goal=goal),
        lambda: t.with_goal(goal),
    ):
        with pytest.raises(fx.TaskError) as e:
            call()
        assert e.value.field == "goal" and words in e.value.problem, str(e.value)


def test_plan_many_refuses_goals_outside_the_limits_and_keeps_off_part_goals_as_statuses(t):
    with pytest.raises(fx.TaskError) as e:
        fx.plan_many(t, goals=[[25, 17.5, 0], [1e300, 0, 0]])
    assert e.value.field == "goals[1]"
    plans = fx.plan_many(t, goals=[[25, 17.5, 0], [50, 50, 0]])
    assert plans[0][0].solved and plans[1][0].status == "invalid_goal"


def test_a_single_goal_array_to_plan_many_says_what_to_pass(t):
    with pytest.raises(ValueError, match=r"got one goal: pass goals=\[goal\]"):
        fx.plan_many(t, goals=np.array([25, 17.5, 0.0]))
    with pytest.raises(ValueError, match=r"expected an \(n, 3\) array"):
        fx.plan_many(t, goals=np.zeros((2, 4)))
    rows = fx.plan_many(t, goals=np.array([[25, 17.5, 0.0]]))
    assert rows[0][0].solved


def test_the_atlas_holds_angles_to_degrees(t):
    with pytest.raises(ValueError, match="outside ±3600°"):
        fx.atlas(t, x=(0, 1, 2), z=(0, 0, 1), theta=(-1e5, 1e5, 3))
    with pytest.raises(ValueError, match="outside ±1000000 mm"):
        fx.atlas(t, x=(0, 1e300, 2), z=(0, 0, 1))


def test_cones_at_a_pose_outside_the_limits_are_refused_not_nan(t):
    with pytest.raises(ValueError, match="x = 1e300 mm is outside"):
        t.cone([1e300, 0, 0])
    c = t.cone([0, 0, 0])
    assert all(np.isfinite(p["generators"]).all() for p in c["pushers"].values())


def test_a_tampered_pickle_with_a_nan_goal_does_not_load(t):
    good = pickle.dumps(t.with_goal([25, 17.5, 0]))
    assert pickle.loads(good) == t.with_goal([25, 17.5, 0])
    ctor, args = t.with_goal([25, 17.5, 0]).__reduce__()
    text, source, goal, region = args
    with pytest.raises(fx.TaskError):
        ctor(text, source, [float("nan"), 0.0, 0.0], region)


def test_execute_refuses_what_verify_rejects(t):
    plan = fx.plan(t, seed=1)
    assert fx.verify(t, plan) == [] and len(fx.execute(t, plan)["t"]) > 0
    raw = json.loads(plan.to_json())
    for edit in (
        lambda p: p.update(task="another-task"),
        lambda p: p.update(cost=p["cost"] + 1),
        lambda p: p.update(pusher_switches=p["pusher_switches"] + 1),
    ):
        p = dict(raw)
        edit(p)
        tampered = fx.Plan.from_json(json.dumps(p))
        assert fx.verify(t, tampered) != []
        with pytest.raises(fx.PlanError, match="does not verify"):
            fx.execute(t, tampered)


def test_a_box_plan_widened_past_the_domain_is_no_certificate():
    box = "\n[uncertainty]\nmass = [0.05, 0.15]\ngrasp_force = [15, 25]\nfinger_friction = [0.7, 0.9]\n"
    from pathlib import Path

    root = Path(__file__).resolve().parents[3]
    text = (root / "crates/fixtureless/tasks/hard/l-bracket.toml").read_text() + box
    task = fx.Task.from_toml(text, name="box-l.toml")
    plan = fx.plan(task, seed=1, propagation="box-cones")
    assert plan.solved and fx.verify(task, plan) == []
    raw = json.loads(plan.to_json())
    raw["uncertainty"]["grasp_force"] = [15, 1e308]
    wide = fx.Plan.from_json(json.dumps(raw))
    faults = fx.verify(task, wide)
    assert any("uncertainty box is not valid" in f for f in faults), faults
    with pytest.raises(fx.PlanError):
        fx.execute(task, wide)


def test_plan_honours_the_files_seed_as_the_cli_does():
    from pathlib import Path

    root = Path(__file__).resolve().parents[3]
    text = (root / "crates/fixtureless/tasks/t-shape.toml").read_text()
    assert "[planner]" not in text
    task = fx.Task.from_toml(text + "\n[planner]\nseed = 7\n")
    assert fx.plan(task).seed == 7
    assert fx.plan(task, seed=3).seed == 3
    assert all(p.seed == 7 for p in fx.plan_many(task)[0])


def test_a_keyword_of_the_wrong_type_is_named_by_its_key(t):
    for key, value in (("step", "x"), ("max_iterations", -1), ("long_pushes", 3)):
        with pytest.raises(fx.TaskError) as e:
            fx.plan(t, **{key: value})
        assert e.value.field == f"planner.{key}", str(e.value)


def test_too_many_threads_is_refused_at_once(t):
    started = time.monotonic()
    with pytest.raises(ValueError, match="from 1 to 1024"):
        fx.plan_many(t, threads=10**6)
    assert time.monotonic() - started < 5


def test_plans_of_a_batch_share_one_task_and_keep_their_goals(t):
    goals = [[25, 17.5, 0], [20, 15, 0]]
    rows = fx.plan_many(t, goals=goals)
    for g, row in zip(goals, rows):
        p = row[0]
        assert fx.verify(t.with_goal(g), p) == []
        assert p._repr_svg_() is not None
        back = pickle.loads(pickle.dumps(p))
        assert back == p and back._repr_svg_() == p._repr_svg_()


@settings(derandomize=True, max_examples=60, deadline=None)
@given(
    goal=st.lists(
        st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.floats(-100, 100)),
        min_size=3,
        max_size=3,
    )
)
def test_fuzzed_goals_give_an_error_or_a_plan_that_verifies(goal):
    t = fx.Task.load("t-shape")
    try:
        plan = fx.plan(t, goal=goal, max_iterations=500)
    except fx.TaskError as e:
        assert e.field == "goal" and e.problem
        return
    assert np.isfinite(plan.poses).all()
    if plan.solved:
        assert fx.verify(t.with_goal(goal), plan) == []


@settings(derandomize=True, max_examples=40, deadline=None)
@given(
    at=st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=3, max_size=3)
)
def test_fuzzed_cone_poses_give_an_error_or_finite_generators(at):
    t = fx.Task.load("t-shape")
    try:
        c = t.cone(at)
    except ValueError as e:
        assert str(e).startswith("at: ")
        return
    assert all(np.isfinite(p["generators"]).all() for p in c["pushers"].values())


def test_plans_carry_the_clis_notes_spelled_as_keywords():
    # The U-channel's default plan changes pusher many times: the note says
    # what may help, in the keywords a Python caller passes.
    t = fx.Task.load("u-channel")
    p = fx.plan(t, max_iterations=2000, time_limit=600)
    assert p.solved and p.pusher_switches > 3
    [note] = [n for n in p.notes if "changes pusher" in n]
    assert 'stop="budget"' in note and "--" not in note, note
    assert pickle.loads(pickle.dumps(p)).notes == p.notes
    # A short, proven-minimal plan has nothing to say.
    assert fx.plan(fx.Task.load("t-shape")).notes == []


@pytest.mark.parametrize(
    "keywords, field, words",
    [
        ({"step": float("nan")}, "planner.step", "nan is not a finite number"),
        ({"time_limit": float("inf")}, "planner.time_limit", "inf is not a finite number"),
        ({"goal_bias": 0.2, "max_iterations": "many"}, "planner.max_iterations", "expected u64"),
        ({"stop": "later"}, "planner.stop", "expected one of `first`"),
        ({"step": object()}, "planner.step", "not a number, string, bool or list"),
        ({"stepp": 1.0}, "planner.stepp", "is not a planner setting"),
        ({"samples_per_pusher": 0}, "planner.samples_per_pusher", "at least 1"),
    ],
)
def test_each_keyword_is_checked_and_named_by_its_own_key(t, keywords, field, words):
    # The CLI's flags and these keywords share the library's override path.
    with pytest.raises(fx.TaskError) as e:
        fx.plan(t, **keywords)
    assert e.value.field == field
    assert words in e.value.problem.lower() or words in e.value.problem, e.value.problem


def test_keywords_change_only_their_own_settings(t):
    a = fx.plan(t, seed=3, max_iterations=20000)
    b = fx.plan(t, seed=3)
    def strip(p):
        d = json.loads(p.to_json())
        del d["stats"]["plan_time_s"]
        return d

    assert strip(a) == strip(b)


@pytest.mark.parametrize(
    "edit, field, words",
    [
        (("friction = 0.5", "frition = 0.5"), "pusher[0].frition", "unknown field `frition`"),
        (("friction = 0.5", 'friction = "high"'), "pusher[0].friction", "invalid type"),
    ],
)
def test_a_parse_error_names_its_field(edit, field, words):
    base = """name = "p"
[object]
polygon = [[-20, -10], [20, -10], [20, 10], [-20, 10]]
[fingers]
radius = 4
[[pusher]]
name = "left"
a = [-20, 10]
b = [-20, -10]
friction = 0.5
[task]
start = [0, 0, 0]
goal = [5, 0, 0]
"""
    fx.Task.from_toml(base)
    with pytest.raises(fx.TaskError) as e:
        fx.Task.from_toml(base.replace(*edit))
    # A typo or a wrong type names the field, as a value out of range does.
    assert e.value.field == field
    assert "line 10" in e.value.problem and words in e.value.problem

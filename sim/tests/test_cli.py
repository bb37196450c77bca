import json
import pathlib

import pytest

from fixtureless_sim.cli import UsageError, _factors, main, plan_is_sampled

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_sampled_plans_are_recognised(tmp_path, bindings):
    t = bindings.Task.load(ROOT / "examples" / "tasks" / "t-shape.toml")
    p = tmp_path / "s.json"
    p.write_text(bindings.plan(t, seed=1, propagation="sampled-dynamics").to_json())
    assert plan_is_sampled(p)
    p.write_text(bindings.plan(t, seed=1).to_json())
    assert not plan_is_sampled(p)
    p.write_text("not json")
    with pytest.raises(UsageError, match="not a plan file"):
        plan_is_sampled(p)


def test_a_plan_for_another_task_is_refused(tmp_path, bindings):
    t = bindings.Task.load(ROOT / "examples" / "tasks" / "t-shape.toml")
    p = tmp_path / "p.json"
    p.write_text(bindings.plan(t, seed=1).to_json())
    assert not plan_is_sampled(p, t.name)
    with pytest.raises(UsageError, match='task: is "t-shape", not "square"'):
        plan_is_sampled(p, "square")


def test_factor_lists_are_checked():
    assert _factors("0.5,1,2", "mass") == (0.5, 1.0, 2.0)
    with pytest.raises(UsageError, match="--mass"):
        _factors("0.5,x", "mass")
    with pytest.raises(UsageError, match="> 0"):
        _factors("0,1", "mass")


def test_bad_input_is_a_message_and_exit_1_not_a_traceback(tmp_path, capsys):
    motion = tmp_path / "m.json"
    motion.write_text("{}")
    assert main([str(tmp_path / "missing.json"), str(motion)]) == 1
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "missing.json" in err

import json

import pytest

from fixtureless_sim.cli import _factors, plan_is_sampled


def test_sampled_plans_are_recognised(tmp_path):
    p = tmp_path / "s.json"
    p.write_text(json.dumps({"task": "t", "propagation": "sampled-dynamics", "steps": []}))
    assert plan_is_sampled(p)
    p.write_text(json.dumps({"task": "t", "steps": []}))
    assert not plan_is_sampled(p)
    p.write_text("not json")
    with pytest.raises(SystemExit, match="not a plan file"):
        plan_is_sampled(p)


def test_factor_lists_are_checked():
    assert _factors("0.5,1,2", "mass") == (0.5, 1.0, 2.0)
    with pytest.raises(SystemExit, match="--mass"):
        _factors("0.5,x", "mass")
    with pytest.raises(SystemExit, match="> 0"):
        _factors("0,1", "mass")

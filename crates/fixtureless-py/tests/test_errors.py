"""Bad input raises TaskError / PlanError naming the file, field and problem."""

import pytest

import fixtureless as fx

GOOD = """
name = "square"
[object]
polygon = [[-25, -25], [25, -25], [25, 25], [-25, 25]]
[fingers]
radius = 8.0
[[pusher]]
name = "left"
a = [-25, 25]
b = [-25, -25]
friction = 0.5
[task]
start = [0, 0, 0]
goal = [10, 0, 0]
"""


def test_a_good_text_loads():
    assert fx.Task.from_toml(GOOD, name="square.toml").name == "square"


@pytest.mark.parametrize(
    "change, field",
    [
        (("radius = 8.0", "radius = -1.0"), "fingers.radius"),
        (("friction = 0.5", "friction = -0.5"), 'pusher[0] "left".friction'),
        (("goal = [10, 0, 0]", "goal = [10, 0, nan]"), "task.goal"),
        (("goal = [10, 0, 0]", "goal = [500, 0, 0]"), "task.goal"),
        # A parse error has no single field; the message still says where.
        (("goal = [10, 0, 0]", "goal = [10, 0]"), ""),
        (("[task]", "[task]\nbogus = 1"), ""),
    ],
)
def test_bad_fields_raise_task_error_with_the_field(change, field):
    text = GOOD.replace(*change)
    with pytest.raises(fx.TaskError) as e:
        fx.Task.from_toml(text, name="square.toml")
    err = e.value
    assert isinstance(err, ValueError)
    assert err.file == "square.toml"
    if field:
        assert err.field == field, str(err)
    assert err.problem and err.problem in str(err)
    assert "square.toml" in str(err)


def test_a_missing_file_names_the_file(tmp_path):
    missing = tmp_path / "nope.toml"
    with pytest.raises(fx.TaskError) as e:
        fx.Task.load(missing)
    assert e.value.file == str(missing)
    assert "cannot read" in e.value.problem


def test_unreadable_plans_raise_plan_error():
    with pytest.raises(fx.PlanError):
        fx.Plan.from_json("{not json")
    with pytest.raises(fx.PlanError) as e:
        fx.Plan.from_json('{"task": "t"}')
    assert isinstance(e.value, ValueError)
    assert e.value.problem


def test_plan_many_needs_a_seed():
    task = fx.Task.from_toml(GOOD)
    with pytest.raises(ValueError):
        fx.plan_many(task, seeds=[])

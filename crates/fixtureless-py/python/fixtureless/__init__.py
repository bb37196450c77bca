"""Regrasp planning for a parallel-jaw gripper by pushing the held object
against fixed features of the environment ("fixtureless fixturing",
Chavan-Dafle & Rodriguez, 2018), from Python.

>>> import fixtureless as fx
>>> task = fx.Task.load("examples/tasks/t-shape.toml")
>>> plan = fx.plan(task, seed=1)
>>> plan.solved, plan.pusher_switches
(True, 1)

Poses are ``[x mm, z mm, θ deg]``: the object's pose in the gripper frame.
Twists are body twists ``[v_x mm, v_z mm, ω rad]``. Invalid input raises
:class:`TaskError` or :class:`PlanError` (both ``ValueError``) with
``.file``, ``.field`` and ``.problem``; a plan that is not solved is a
status (``plan.solved``, ``plan.status``), never an exception.
"""

from ._fixtureless import (
    Plan,
    PlanError,
    Task,
    TaskError,
    execute,
    import_part,
    plan,
    plan_many,
    verify,
)
from ._atlas import atlas

__all__ = [
    "atlas",
    "Plan",
    "PlanError",
    "Task",
    "TaskError",
    "execute",
    "import_part",
    "plan",
    "plan_many",
    "verify",
]
__version__ = "0.1.0"

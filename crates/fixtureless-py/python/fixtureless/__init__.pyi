from ._fixtureless import (
    Plan as Plan,
    PlanError as PlanError,
    Task as Task,
    TaskError as TaskError,
    execute as execute,
    plan as plan,
    plan_many as plan_many,
    verify as verify,
)

from ._atlas import atlas as atlas
from . import ray as ray

__version__: str

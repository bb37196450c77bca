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

__version__: str

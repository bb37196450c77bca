"""Types of the native module (PyO3); see ``fixtureless`` for the API."""

from os import PathLike
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

Pose = Union[Sequence[float], npt.NDArray[np.float64]]

class TaskError(ValueError):
    """An invalid task file or planner setting."""

    file: Optional[str]
    field: str
    problem: str

class PlanError(ValueError):
    """An unreadable or invalid plan."""

    file: Optional[str]
    field: str
    problem: str

class Task:
    """A validated regrasp task and its ``[planner]`` settings."""

    @staticmethod
    def load(path: Union[str, PathLike[str]]) -> Task:
        """Reads and validates a task file (TOML), or a built-in task by name
        (``"t-shape"``, ``"u-channel"``, …) when no such file exists; raises
        ``TaskError``."""
    @staticmethod
    def from_toml(text: str, name: Optional[str] = None) -> Task:
        """Parses and validates a task from TOML text; ``name`` labels messages."""
    @staticmethod
    def from_dict(d: Dict[str, Any], name: Optional[str] = None) -> Task:
        """A task from a dict of the task file's tables, validated as a
        file; ``TaskError.field`` names the key (``None`` values are errors)."""
    @staticmethod
    def from_polygon(
        outline: Any,
        holes: Optional[Sequence[Any]] = None,
        *,
        start: Sequence[float],
        goal: Optional[Sequence[float]] = None,
        goal_region: Optional[Dict[str, Tuple[float, float]]] = None,
        fingers: Union[float, Dict[str, Any]],
        pushers: Union[str, Sequence[Dict[str, Any]]] = "auto",
        friction: Optional[Union[float, Tuple[float, float]]] = None,
        mass: Optional[float] = None,
        thickness: Optional[float] = None,
        center_of_mass: Optional[Sequence[float]] = None,
        features: Optional[Union[Dict[str, Any], Sequence[Dict[str, Any]]]] = None,
        planner: Optional[Dict[str, Any]] = None,
        name: str = "polygon",
    ) -> Task:
        """A task from an outline (``(n, 2)`` array, list of points, or a
        ``__geo_interface__`` Polygon whose interiors are the holes), turned
        counter-clockwise; ``pushers="auto"`` makes every face a pusher."""
    def to_toml(self) -> str:
        """The task file's text (as read, or with ``with_goal``'s goal put in)."""
    def with_goal(self, goal: Pose) -> Task:
        """The same task aimed at ``goal`` (x mm, z mm, θ deg)."""
    def with_goal_region(
        self, x: Tuple[float, float], z: Tuple[float, float], theta: Tuple[float, float]
    ) -> Task:
        """The same task with a goal region (``(min, max)`` each, mm, mm, deg):
        any pose of the box will do. ``TaskError`` naming ``goal_region.x``
        (``.z``, ``.theta``) for a bad range, ``goal_region`` when the pad fits
        at no pose of it."""
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str:
        """The path, or the name given to ``from_toml``."""
    @property
    def pushers(self) -> List[str]:
        """Pusher names, in file order."""
    @property
    def usable_pushers(self) -> List[str]:
        """Pushers robust planning may use."""
    @property
    def warnings(self) -> List[str]: ...
    @property
    def start(self) -> npt.NDArray[np.float64]:
        """(3,): x mm, z mm, θ deg."""
    @property
    def goal(self) -> npt.NDArray[np.float64]:
        """(3,): x mm, z mm, θ deg (for a goal region, the pose planned
        towards)."""
    @property
    def goal_region(self) -> Optional[Dict[str, Tuple[float, float]]]:
        """``[task] goal_region``: ``{"x": (min, max), "z": ..., "theta": ...}``
        (mm, mm, deg), any pose of which will do; ``None`` for a goal pose."""
    @property
    def feature(self) -> Dict[str, Any]:
        """The first feature (the only one of a task with one ``[feature]``
        table): ``{"position": [x, z], "width": w}`` (mm), with ``"depth"``
        (along Y), ``"height"`` (above the floor), ``"name"`` and
        ``"friction"`` (``[low, high]``) when the task gives them."""
    @property
    def features(self) -> List[Dict[str, Any]]:
        """Every feature, in the task's order (``[[feature]]`` tables are
        named)."""
    @property
    def pusher_features(self) -> Dict[str, str]:
        """The name of the feature each pusher rests on, by pusher name
        (``"ledge"`` for a task's single unnamed one)."""
    def check(self) -> Dict[str, Any]:
        """What ``fixtureless check --json`` prints."""
    def cone(self, at: Pose) -> Dict[str, Any]:
        """``{"finger_center": (2,) mm, "pushers": {name: {"balanced": bool,
        "generators": (k, 3) [v_x, v_z, ω rad]}}}``."""
    def _repr_svg_(self) -> str: ...

class Plan:
    """A regrasp plan, as ``fixtureless plan --json`` writes it."""

    @staticmethod
    def from_json(text: str, task: Optional[Task] = None) -> Plan:
        """Reads a plan; raises ``PlanError``."""
    def to_json(self) -> str:
        """Exactly what ``fixtureless plan --json`` prints."""
    @property
    def solved(self) -> bool: ...
    @property
    def status(self) -> str:
        """``solved``, ``iteration_budget_spent``, ``time_budget_spent``,
        ``cancelled``, ``no_usable_pusher``, ``invalid_start``,
        ``invalid_goal`` or ``goal_unreachable``."""
    @property
    def cost(self) -> float: ...
    @property
    def pusher_switches(self) -> int: ...
    @property
    def switch_lower_bound(self) -> Optional[int]: ...
    @property
    def cone_margin(self) -> Optional[float]:
        """The cone margin every push keeps (each still sticks with
        ``1 - cone_margin`` of its pusher's friction); ``None`` for a plan
        made with none."""
    @property
    def seed(self) -> int: ...
    @property
    def plan_time_s(self) -> float:
        """Planning time, seconds."""
    @property
    def propagation(self) -> str:
        """``robust-cones`` or ``sampled-dynamics``."""
    @property
    def iterations(self) -> int: ...
    @property
    def closest(self) -> Optional[npt.NDArray[np.float64]]:
        """(3,) the pose nearest the goal, for an unsolved plan."""
    @property
    def poses(self) -> npt.NDArray[np.float64]:
        """(n+1, 3): the start, then each push's end; x mm, z mm, θ deg."""
    @property
    def notes(self) -> List[str]:
        """What the planner found to say and what may help (the CLI's
        ``note:`` lines, settings spelled as keywords); empty for plans
        read from JSON or made by ``plan_many``."""
    @property
    def twists(self) -> npt.NDArray[np.float64]:
        """(n, 3): body twists [v_x mm, v_z mm, ω rad]. ω is in radians
        while ``poses`` are in degrees: a twist is the paper's ``v =
        log(from⁻¹ · to)``, as ``plan --json`` writes it;
        ``np.degrees(plan.twists[:, 2])`` gives degrees."""
    @property
    def pushers(self) -> List[str]:
        """The pusher of each push."""
    @property
    def task_name(self) -> str: ...
    def _repr_svg_(self) -> Optional[str]: ...

def plan(
    task: Task,
    seed: Optional[int] = None,
    goal: Optional[Pose] = None,
    time_limit: Optional[float] = None,
    goal_region: Optional[Dict[str, Tuple[float, float]]] = None,
    **planner_settings: Any,
) -> Plan:
    """Plans a regrasp; ``seed`` defaults to the file's ``[planner] seed``;
    ``goal`` (``[x mm, z mm, θ deg]``, checked as the file's goal: a
    ``TaskError`` naming ``goal`` outside the limits or off the part)
    replaces the task's goal, or ``goal_region`` (``{"x": (min, max), "z":
    ..., "theta": ...}``, mm, mm, deg) with a box any pose of which will do;
    ``time_limit`` in seconds; any ``[planner]`` key as a keyword. Ctrl-C
    raises ``KeyboardInterrupt``."""

def plan_many(
    task: Task,
    goals: Optional[Union[Sequence[Pose], npt.NDArray[np.float64]]] = None,
    seeds: Optional[Sequence[int]] = None,
    threads: Optional[int] = None,
    time_limit: Optional[float] = None,
    **planner_settings: Any,
) -> List[List[Plan]]:
    """``plans[goal][seed]``, in parallel with the GIL released: ``goals``
    an ``(n, 3)`` array or list of triples (a goal off the part is
    ``invalid_goal`` in its slot), ``seeds`` default ``[the file's seed]``,
    ``threads`` at most 1024; every plan shares the one task."""

def verify(task: Task, plan: Plan) -> List[str]:
    """The plan's faults; empty when certified."""

def execute(task: Task, plan: Plan) -> Dict[str, Any]:
    """The motion against the task's features: ``t`` (m,) s, ``gripper``
    and ``object`` (m, 3) world poses, ``phase``, ``pusher`` and
    ``on_feature`` lists, ``features`` and ``feature`` (the first)."""

def _atlas(
    task: Task,
    x: Tuple[float, float, int],
    z: Tuple[float, float, int],
    theta: Optional[Tuple[float, float, int]] = None,
    seeds: int = 1,
    threads: Optional[int] = None,
    time_limit: Optional[float] = None,
    cells: Optional[Tuple[int, int]] = None,
    regions: bool = False,
    **planner_settings: Any,
) -> Dict[str, Any]:
    """The atlas as ``atlas.json`` holds it; ``cells``: a shard's range;
    ``regions``: each cell its goal region."""

def import_part(
    path: Union[str, "PathLike[str]"],
    *,
    normal: Optional[Sequence[float]] = None,
    point: Optional[Sequence[float]] = None,
    density: float = 2700.0,
    pad_radius: Optional[float] = None,
    friction: float = 0.5,
    simplify: Optional[float] = None,
    thickness: Optional[float] = None,
    tolerance: float = 0.05,
    units: Optional[str] = None,
) -> Task:
    """The task of a mesh (``.stl``, binary or ASCII, or ``.obj``) sliced by
    the grasp plane (default: through the solid's centroid, normal to its
    thinnest principal axis), or of an SVG or DXF drawing (``thickness`` mm
    thick, curves flattened to ``tolerance`` mm, a DXF's ``units`` -- ``"mm"``,
    ``"in"``, ... -- instead of the file's), as ``fixtureless import`` writes
    it."""

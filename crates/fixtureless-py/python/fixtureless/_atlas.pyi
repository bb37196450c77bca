from typing import Any, Dict, Optional, Tuple

import numpy as np

from ._fixtureless import Task

Range = Tuple[float, float, int]

def switches_of(result: Dict[str, Any]) -> np.ndarray: ...
def atlas(
    task: Task,
    x: Range,
    z: Range,
    theta: Optional[Range] = None,
    seeds: int = 1,
    threads: Optional[int] = None,
    time_limit: Optional[float] = None,
    regions: bool = False,
    **planner_settings: Any,
) -> Dict[str, Any]:
    """The regrasp atlas (``atlas.json``'s content) plus ``switches``
    ``(nx, nz, nθ)``, NaN where not solved; ``regions``: each cell its
    goal region."""

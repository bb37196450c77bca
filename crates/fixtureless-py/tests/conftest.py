"""Shared fixtures: the repository's task files and the CLI binary."""

import os
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
TASKS = ROOT / "crates" / "fixtureless" / "tasks"


@pytest.fixture
def tasks() -> Path:
    """The built-in example tasks (``examples/tasks``)."""
    return TASKS


@pytest.fixture
def fixtureless_bin() -> str:
    """The ``fixtureless`` CLI: ``$FIXTURELESS_BIN``, a built target, or PATH."""
    env = os.environ.get("FIXTURELESS_BIN")
    if env:
        return env
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "fixtureless"
        if p.exists():
            return str(p)
    found = shutil.which("fixtureless")
    if found is None:
        pytest.skip("no fixtureless binary: set FIXTURELESS_BIN or build the CLI")
    return found

"""Test support: the `fixtureless` bindings that read task and plan files,
and the `fixtureless` binary (for the JSON its commands print).

The binary is $FIXTURELESS_BIN, else a build in the repository's target/.
A test that needs either is skipped without it, except under CI (`CI`
set), where `.ci/run` installs both first and a missing one is a failure.
"""

import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _find():
    if os.environ.get("FIXTURELESS_BIN"):
        return os.environ["FIXTURELESS_BIN"]
    for profile in ("debug", "release"):
        p = ROOT / "target" / profile / "fixtureless"
        if p.is_file():
            return str(p)
    return None


@pytest.fixture(scope="session")
def fixtureless_bin():
    exe = _find()
    if exe is None:
        if os.environ.get("CI"):
            pytest.fail("the fixtureless binary is required under CI (cargo build -p fixtureless-cli)")
        pytest.skip("no fixtureless binary: run `cargo build -p fixtureless-cli` or set FIXTURELESS_BIN")
    os.environ["FIXTURELESS_BIN"] = exe
    return exe


@pytest.fixture(scope="session")
def bindings():
    """The `fixtureless` Python package (pip install ./crates/fixtureless-py)."""
    try:
        import fixtureless
    except ImportError:
        if os.environ.get("CI"):
            pytest.fail("the fixtureless bindings are required under CI (pip install ./crates/fixtureless-py)")
        pytest.skip("no fixtureless bindings: pip install ./crates/fixtureless-py")
    return fixtureless

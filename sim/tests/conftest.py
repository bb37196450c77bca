"""Test support: the `fixtureless` binary that resolves task files.

Found as $FIXTURELESS_BIN, else a build in the repository's target/; a test
that needs it is skipped without one, except under CI (`CI` set), where
`.ci/run` builds it first and a missing binary is a failure.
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

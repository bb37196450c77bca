"""Ctrl-C stops a long plan or plan_many: a SIGINT sent from another thread
becomes KeyboardInterrupt, and the run stops (the cancel flag)."""

import os
import signal
import threading
import time

import pytest

import fixtureless as fx

# The square prism with only its bottom face, turned a quarter turn about
# the pad: no cone argument refuses it, and the bottom face alone does not
# get there, so the run goes on until stopped.
ENDLESS = """
name = "bottom-only"
[object]
polygon = [[-50,-12.5],[50,-12.5],[50,12.5],[-50,12.5]]
[fingers]
radius = 8.0
[[pusher]]
name = "bottom"
a = [-50, -12.5]
b = [50, -12.5]
friction = 0.2
[task]
start = [0, 0, 0]
goal = [0, 0, 90]
[planner]
max_iterations = 1000000000000
time_limit = 120
"""


def interrupt_after(seconds: float) -> list:
    sent = []

    def fire():
        time.sleep(seconds)
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=fire, daemon=True).start()
    return sent


@pytest.fixture
def python_handles_sigint():
    """Python's own SIGINT handler, whatever this process inherited: a
    shell starting a job in the background (`cmd &`) sets SIGINT to
    ignored, and Python then leaves it so."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


@pytest.mark.parametrize("call", ["plan", "plan_many"])
def test_sigint_raises_keyboard_interrupt_promptly(call, python_handles_sigint):
    task = fx.Task.from_toml(ENDLESS)
    sent = interrupt_after(0.3)
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        if call == "plan":
            fx.plan(task, seed=1)
        else:
            fx.plan_many(task, seeds=[1, 2, 3, 4], threads=2)
    latency = time.monotonic() - sent[0]
    assert time.monotonic() - started < 5.0
    # Polled every 20 ms; generous for a loaded CI machine.
    assert latency < 0.5, latency

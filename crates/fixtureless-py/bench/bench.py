"""Measures the bindings: what `fx.plan` adds over the Rust planner, and
`plan_many`'s speed-up from 1 to 2 threads on a batch of 200 goals.

    python crates/fixtureless-py/bench/bench.py

The overhead is the wall time of one `fx.plan` call minus the planner's
own time as the Rust run records it (`plan.plan_time_s`), median over many
calls of the square prism (a 1 µs plan, so the binding's cost shows).
"""

import statistics
import time
from pathlib import Path

import numpy as np

import fixtureless as fx

TASKS = Path(__file__).resolve().parents[2] / "fixtureless" / "tasks"


def overhead(calls: int = 3000) -> None:
    task = fx.Task.load(TASKS / "square-prism-offset.toml")
    for _ in range(200):
        fx.plan(task, seed=1)
    extra, wall = [], []
    for k in range(calls):
        t0 = time.perf_counter()
        p = fx.plan(task, seed=1 + k % 100)
        dt = time.perf_counter() - t0
        wall.append(dt)
        extra.append(dt - p.plan_time_s)
    print(
        f"fx.plan on {task.name}: median call {statistics.median(wall) * 1e6:.1f} µs, "
        f"planner {statistics.median(w - e for w, e in zip(wall, extra)) * 1e6:.1f} µs, "
        f"added by the binding {statistics.median(extra) * 1e6:.1f} µs (median of {calls})"
    )


def batch(n: int = 200, repeats: int = 11) -> None:
    task = fx.Task.load(TASKS / "t-shape.toml")
    rng = np.random.default_rng(1)
    # Goals where the pad fits (a one-iteration plan says `invalid_goal`
    # otherwise), around the task's own.
    goals = []
    while len(goals) < n:
        g = [rng.uniform(15, 35), rng.uniform(10, 20), rng.uniform(-10, 10)]
        if fx.plan(task, goal=g, max_iterations=1, long_pushes=False).status != "invalid_goal":
            goals.append(g)
    goals = np.array(goals)
    # Interleaved runs, so a slow spell of the machine hits both.
    runs = {1: [], 2: []}
    for _ in range(repeats):
        for threads in (1, 2):
            t0 = time.perf_counter()
            plans = fx.plan_many(task, goals=goals, seeds=[1], threads=threads)
            runs[threads].append(time.perf_counter() - t0)
    times = {k: statistics.median(v) for k, v in runs.items()}
    solved = sum(p.solved for row in plans for p in row)
    print(
        f"plan_many, {n} goals on {task.name} ({solved} solved): "
        f"1 thread {times[1] * 1e3:.1f} ms, 2 threads {times[2] * 1e3:.1f} ms, "
        f"speed-up {times[1] / times[2]:.2f}x (median of {repeats})"
    )


if __name__ == "__main__":
    overhead()
    batch()

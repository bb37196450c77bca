"""fixtureless-sim: replay a motion.json open loop in MuJoCo.

    fixtureless-sim TASK.toml MOTION.json [--point | --mass F,.. --grasp-force F,.. --finger-friction F,..]
                    [--json] [--plot FILE.png]
    fixtureless-sim TASK.toml MOTION.json --repeat 20 [--seed 1]
    fixtureless-sim TASK.toml MOTION.json --box [--at M,N,MU ...]   # the [uncertainty] box's 8 corners
    fixtureless-sim TASK.toml MOTION.json --at 0.2,10,0.4 [--at ...]  # given points (kg, N, mu_c)

Each replay prints its progress (point k of n, elapsed) on stderr.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import json
import random
import sys
import time

from . import replay as rp
from . import task as tk

GRASP_FORCE_FACTORS = (0.5, 1.0, 2.0)
FINGER_FRICTION_FACTORS = (0.75, 1.25)
MASS_FACTORS = (1.0, 2.0)


@contextlib.contextmanager
def _stdout_to_stderr():
    """MuJoCo's C library prints its warnings ("Linesearch objective is not
    convex") on file descriptor 1; while replaying for --json they go to
    stderr, so that stdout is JSON alone."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        os.dup2(2, 1)
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


class UsageError(ValueError):
    """A bad command-line value; the message names the flag or file."""


def _factors(text, name):
    try:
        vals = tuple(float(x) for x in text.split(","))
    except ValueError:
        raise UsageError(f"--{name}: expected comma-separated numbers, got '{text}'") from None
    if not vals or any(not (v > 0) for v in vals):
        raise UsageError(f"--{name}: every factor must be > 0, got '{text}'")
    return vals


def plan_is_sampled(path, task_name=None):
    """Whether a plan file records the sampled-dynamics propagation (read
    by the ``fixtureless`` bindings). With ``task_name``, a plan made for
    another task is refused, as the motion of another task is."""
    try:
        import fixtureless
    except ImportError:
        raise UsageError("the fixtureless Python package is needed to read plan files: "
                         "pip install ./crates/fixtureless-py") from None
    try:
        with open(path) as f:
            text = f.read()
        plan = fixtureless.Plan.from_json(text)
    except (OSError, ValueError) as e:
        raise UsageError(f"{path}: not a plan file: {e}") from None
    if task_name is not None and plan.task_name != task_name:
        raise UsageError(f"{path}: task: is \"{plan.task_name}\", not \"{task_name}\"")
    return plan.propagation == "sampled-dynamics"


def table(results):
    lines = [
        f"{'mass kg':>8} {'force N':>8} {'mu_c':>6} | {'push':<12} {'max|dX| mm':>10} {'max|dZ| mm':>10} {'max|dθ| °':>9} |"
        f" {'final err mm':>12} {'final err °':>11} {'lost':>5}"
    ]
    for r in results:
        first = True
        for s in r.segments or [None]:
            head = f"{r.mass:>8.3f} {r.grasp_force:>8.2f} {r.finger_friction:>6.2f}" if first else " " * 24
            seg = (
                f"{s.pusher:<12} {s.max_dx_mm:>10.4f} {s.max_dz_mm:>10.4f} {s.max_dtheta_deg:>9.4f}"
                if s
                else f"{'-':<12} {'':>10} {'':>10} {'':>9}"
            )
            tail = (
                f" {r.final_error_mm:>12.4f} {r.final_error_deg:>11.4f} {str(r.grasp_lost).lower():>5}"
                if first
                else ""
            )
            lines.append(f"{head} | {seg} |{tail}")
            first = False
    return "\n".join(lines)


def push_stretches(trace):
    """The pushes of a trace: (first, last) sample indices of each run of
    push phases."""
    out, start = [], None
    phases = trace["phase"]
    for i, ph in enumerate(phases):
        if ph == "push" and start is None:
            start = i
        if ph != "push" and start is not None:
            out.append((start, i - 1))
            start = None
    if start is not None:
        out.append((start, len(phases) - 1))
    return out


def plot(results, path, title, pushers=None):
    """ΔX, ΔZ and Δθ of the object relative to the ledge during each push
    (from the push's start), against time spent pushing: the transfers
    between pushes are cut out of the time axis, each push is labelled with
    its pusher, and the paper's bounds (0.2 mm in X, 0.1 mm in Z) are drawn."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    labelled = False
    for r in results:
        tr = r.trace
        if not len(tr.get("t", [])):
            continue
        offset, first = 0.0, True
        for k, (a, b) in enumerate(push_stretches(tr)):
            t0 = tr["t"][a]
            ts = [offset + t - t0 for t in tr["t"][a:b + 1]]
            series = [
                [x - tr["x"][a] for x in tr["x"][a:b + 1]],
                [z - tr["z"][a] for z in tr["z"][a:b + 1]],
                [th - tr["theta"][a] for th in tr["theta"][a:b + 1]],
            ]
            for ax, ys in zip(axes, series):
                ax.plot(ts, ys, color=f"C{results.index(r)}",
                        label=f"grasp force {r.grasp_force:g} N" if first and ax is axes[0] else None)
            if not labelled:
                for ax in axes:
                    ax.axvline(offset, color="0.75", lw=0.8)
                name = pushers[k] if pushers and k < len(pushers) else (r.segments[k].pusher if k < len(r.segments) else "")
                axes[0].annotate(name, (offset, 1.0), xycoords=("data", "axes fraction"),
                                 xytext=(3, -12), textcoords="offset points", fontsize=8, color="0.3")
            first = False
            offset = ts[-1]
        labelled = True
    axes[0].set_ylabel("ΔX (mm)")
    axes[1].set_ylabel("ΔZ (mm)")
    axes[2].set_ylabel("Δθ (°)")
    axes[2].set_xlabel("time pushing (s; transfers between pushes cut out)")
    for a, lim in zip(axes, (0.2, 0.1)):  # the paper's bounds: 0.2 mm in X, 0.1 mm in Z
        a.axhline(lim, color="0.6", lw=0.8, ls="--")
        a.axhline(-lim, color="0.6", lw=0.8, ls="--")
    for a in axes:
        a.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="lower right")
    axes[0].set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _video_options(args):
    if not args.video:
        return None
    try:
        w, h = (int(v) for v in args.video_size.lower().split("x"))
    except ValueError:
        raise UsageError(f"--video-size: expected WxH (e.g. 640x480), got '{args.video_size}'") from None
    if not (16 <= w <= 4096 and 16 <= h <= 4096):
        raise UsageError(f"--video-size: each side must be 16 to 4096 pixels, got '{args.video_size}'")
    if not (args.video.endswith(".mp4") or args.video.endswith(".gif")):
        raise UsageError(f"--video: {args.video}: the file must end in .mp4 or .gif")
    if not (args.video_speed > 0 and args.video_fps > 0):
        raise UsageError("--video-speed and --video-fps must be > 0")
    return {"path": args.video, "width": w, "height": h, "fps": args.video_fps, "speed": args.video_speed}


def _replay_all(task, motion, points, args, results, started):
    video = _video_options(args)
    for k, (m, n, mu) in enumerate(points, 1):
        print(f"point {k} of {len(points)}: mass {m:g} kg, grasp force {n:g} N, finger friction {mu:g} "
              f"(elapsed {time.monotonic() - started:.0f} s)", file=sys.stderr, flush=True)
        results.append(rp.replay(task, motion, mass=m, grasp_force=n, finger_friction=mu,
                                 keep_trace=bool(args.plot), upright_gripper=args.upright_gripper,
                                 tilt_deg=args.tilt, push_grasp_force=args.push_grasp_force,
                                 video=video if k == 1 else None))
        if video is not None and k == 1:
            print(f"video of point 1 written to {video['path']} ({results[-1].video_frames} frames)",
                  file=sys.stderr, flush=True)


def _successes(results):
    """Per run: no grasp lost, final pose within 1 mm and 1°, push drift
    under 0.2 mm X and 0.1 mm Z (the paper's), no finger on the ledge, no
    touch of a feature outside its push."""
    return [
        not r.grasp_lost and r.final_error_mm <= 1.0 and r.final_error_deg <= 1.0
        and all(s.max_dx_mm < 0.2 and s.max_dz_mm < 0.1 for s in r.segments)
        and r.finger_hit_ledge_s is None
        and r.stray_touch is None
        for r in results
    ]


def main(argv=None):
    try:
        return run(argv)
    except (ValueError, OSError) as e:  # TaskError, MotionError, UsageError
        print(f"error: {e}", file=sys.stderr)
        return 1


def run(argv=None):
    ap = argparse.ArgumentParser(prog="fixtureless-sim", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("task", help="the task file (TOML; read by the fixtureless Python package), "
                    "or the JSON of `fixtureless check TASK --json`")
    ap.add_argument("motion", help="motion.json from `fixtureless execute`")
    ap.add_argument("--point", action="store_true", help="only the task's nominal parameters")
    ap.add_argument("--grasp-force", default=",".join(map(str, GRASP_FORCE_FACTORS)),
                    help="grasp force factors of the task's value (default 0.5,1,2)")
    ap.add_argument("--finger-friction", default=",".join(map(str, FINGER_FRICTION_FACTORS)),
                    help="finger friction factors (default 0.75,1.25)")
    ap.add_argument("--mass", default=",".join(map(str, MASS_FACTORS)),
                    help="mass factors (default 1,2)")
    ap.add_argument("--upright-gripper", action="store_true",
                    help="gravity follows the gripper (how a sampled-dynamics plan is executed)")
    ap.add_argument("--plan", help="the plan the motion came from: a sampled-dynamics plan "
                    "turns --upright-gripper on")
    ap.add_argument("--repeat", type=int, default=0,
                    help="replay N times in a row with grasp force and finger friction drawn per run")
    ap.add_argument("--seed", type=int, default=1, help="seed of --repeat's draws")
    ap.add_argument("--box", action="store_true",
                    help="the 8 corners of the task's [uncertainty] box (mass, grasp force, finger friction)")
    ap.add_argument("--at", action="append", default=[], metavar="M,N,MU",
                    help="a point: mass kg, grasp force N, finger friction (repeatable; adds to --box)")
    ap.add_argument("--tilt", type=float, default=0.0, metavar="DEG",
                    help="tilt the world: gravity turned by DEG about +y (clockwise as drawn)")
    ap.add_argument("--push-grasp-force", type=float, metavar="N",
                    help="squeeze with N newtons during pushes only (transfers keep the point's grasp force)")
    ap.add_argument("--video", metavar="FILE", help="render the (first point's) replay offscreen to FILE "
                    "(.mp4 or .gif): a side view with the ledge, object, pads and a caption of the current push")
    ap.add_argument("--video-speed", type=float, default=5.0, metavar="X",
                    help="the video plays the motion X times faster than real time (default 5)")
    ap.add_argument("--video-fps", type=int, default=25, metavar="N", help="video frames per second (default 25)")
    ap.add_argument("--video-size", default="640x480", metavar="WxH", help="video frame size (default 640x480)")
    ap.add_argument("--json", action="store_true", help="print JSON")
    ap.add_argument("--plot", help="PNG of displacement against time per grasp force")
    args = ap.parse_args(argv)
    if not (abs(args.tilt) <= 90.0):
        raise UsageError(f"--tilt: must be within ±90°, got {args.tilt}")
    if args.push_grasp_force is not None and not (args.push_grasp_force >= 0.0):
        raise UsageError(f"--push-grasp-force: must be ≥ 0, got {args.push_grasp_force}")

    task = tk.load(args.task)
    motion = rp.load_motion(args.motion)
    if args.plan and plan_is_sampled(args.plan, task.name):
        args.upright_gripper = True
    if motion.get("task") != task.name:
        raise UsageError(f"{args.motion}: task: is \"{motion.get('task')}\", not \"{task.name}\"")
    points = []
    if args.box:
        missing = [k for k in ("mass", "grasp_force", "finger_friction") if k not in (task.uncertainty or {})]
        if missing:
            raise UsageError(f"--box: the task gives no [uncertainty] {missing[0]} range")
        u = task.uncertainty
        points += [(m, n, mu) for m in u["mass"] for n in u["grasp_force"] for mu in u["finger_friction"]]
    for text in args.at:
        vals = _factors(text, "at")
        if len(vals) != 3:
            raise UsageError(f"--at: expected mass,grasp_force,finger_friction (3 numbers), got '{text}'")
        points.append(vals)
    if args.box or args.at:
        pass  # the points above
    elif args.repeat:
        rng = random.Random(args.seed)
        for _ in range(args.repeat):
            points.append((task.mass, task.grasp_force * rng.uniform(0.5, 2.0),
                           task.finger_friction * rng.uniform(0.75, 1.25)))
    elif args.point:
        points.append((task.mass, task.grasp_force, task.finger_friction))
    else:
        for fm in _factors(args.mass, "mass"):
            for fn in _factors(args.grasp_force, "grasp-force"):
                for fmu in _factors(args.finger_friction, "finger-friction"):
                    points.append((task.mass * fm, task.grasp_force * fn, task.finger_friction * fmu))
    results = []
    started = time.monotonic()
    quiet = _stdout_to_stderr() if args.json else contextlib.nullcontext()
    with quiet:
        _replay_all(task, motion, points, args, results, started)
    print(f"{len(points)} replay{'s' if len(points) != 1 else ''} in {time.monotonic() - started:.0f} s",
          file=sys.stderr, flush=True)
    ok = _successes(results)
    if args.json:
        print(json.dumps({"task": task.name, "runs": [r.summary() for r in results],
                          "successes": sum(ok), "of": len(ok)}, indent=1))
    else:
        print(f"{task.name}: {len(results)} replay{'s' if len(results) != 1 else ''} in MuJoCo"
              f"{' (gravity follows the upright gripper)' if args.upright_gripper else ''}")
        print(table(results))
        for r in results:
            if r.finger_hit_ledge_s is not None:
                print(f"a finger hit the ledge at t = {r.finger_hit_ledge_s:.3f} s (mass {r.mass:g} kg, "
                      f"grasp force {r.grasp_force:g} N): the ledge is at least as deep as the object is thick")
            if r.stray_touch is not None:
                s = r.stray_touch
                print(f"the object touched feature {s['feature']} at t = {s['t']:.3f} s during a {s['phase']} "
                      f"(mass {r.mass:g} kg, grasp force {r.grasp_force:g} N): outside a push on it")
        features = sorted({s.feature for r in results for s in r.segments})
        if len(features) > 1:
            pushes = [f"{s.pusher} on {s.feature}" for s in results[0].segments]
            print(f"pushes on {len(features)} features ({', '.join(features)}): {'; '.join(pushes)}")
        print(f"successes (no grasp lost, no finger on the ledge, no feature touched outside its push, final pose within 1 mm and 1°, push drift under 0.2 mm X and 0.1 mm Z): "
              f"{sum(ok)} of {len(ok)}")
    if args.plot:
        nominal = [r for r in results if abs(r.mass - task.mass) < 1e-12
                   and abs(r.finger_friction - min(p[2] for p in points)) < 1e-12] or results
        plot(nominal, args.plot, f"{task.name}: object displacement relative to the ledge during pushes")
        print(f"plot written to {args.plot}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

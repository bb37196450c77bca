"""Open-loop replay of a motion in MuJoCo and the measurements the paper
reports: the object's drift relative to the ledge during each push, the
final pose in the grasp against the plan's goal, and whether the grasp was
lost."""

from __future__ import annotations

import bisect
import json
import math
from dataclasses import dataclass, field, asdict

import mujoco
import numpy as np

from . import scene
from .task import Task, wrap_deg

CONTROL_PERIOD = 1e-3  # s between mocap updates
SETTLE = 0.3  # s holding the start pose before the motion
HOLD = 0.2  # s holding the end pose after it
LOST_TRACKING_MM = 3.0  # grasp lost: the object leaves its planned pose in the grasp by this
LOST_TRACKING_DEG = 3.0
LOST_CONTACT_S = 0.02  # ...or a pad loses the object for this long


def compose(a, b):
    """a · b for poses (x, z, θ) in the paper's convention."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return (c * b[0] + s * b[1] + a[0], -s * b[0] + c * b[1] + a[1], a[2] + b[2])


def inverse(a):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (-(c * a[0] - s * a[1]), -(s * a[0] + c * a[1]), -a[2])


@dataclass
class Segment:
    pusher: str
    start: float
    end: float
    # The feature the push used (the motion's name for it).
    feature: str = "ledge"
    max_dx_mm: float = 0.0
    max_dz_mm: float = 0.0
    max_dtheta_deg: float = 0.0


@dataclass
class Result:
    task: str
    mass: float
    grasp_force: float
    finger_friction: float
    segments: list = field(default_factory=list)
    final_in_grasp: tuple = ()
    goal: tuple = ()
    final_error_mm: float = 0.0
    final_error_deg: float = 0.0
    max_tracking_error_mm: float = 0.0
    grasp_lost: bool = False
    # Only in a scene whose ledge the fingers cannot pass beside: the first
    # time (s) a finger touched the ledge, or None.
    finger_hit_ledge_s: object = None
    # The first touch of a feature outside a push, or of another feature
    # than the push's: {"t": s, "feature": name, "phase": phase}, or None.
    stray_touch: object = None
    tilt_deg: float = 0.0
    push_grasp_force: object = None
    video_frames: int = 0
    trace: dict = field(default_factory=dict)

    def summary(self):
        d = asdict(self)
        d.pop("trace")
        return d


class MotionError(ValueError):
    """A motion file the replay cannot use; the message names the file."""


def load_motion(path):
    try:
        with open(path) as f:
            m = json.load(f)
    except (OSError, ValueError) as e:
        raise MotionError(f"{path}: not a motion file: {e}") from None
    if not isinstance(m, dict) or not m.get("waypoints"):
        raise MotionError(f"{path}: waypoints: missing or empty")
    return m


def _pose_of(data, body):
    x, _, z = data.xpos[body]
    q = data.xquat[body]
    return (x * 1e3, z * 1e3, 2.0 * math.atan2(q[2], q[0]))


def replay(task: Task, motion, mass=None, grasp_force=None, finger_friction=None,
           keep_trace=False, upright_gripper=False, tilt_deg=0.0, push_grasp_force=None,
           video=None):
    """Replays `motion` (a loaded motion.json) and measures it.

    With `upright_gripper`, gravity follows the gripper (it stays along the
    gripper's −z), as the prior planners assume: the scene is then the
    ledge's frame of a world in which the gripper is upright and the feature
    moves, which is how a sampled-dynamics plan is executed."""
    mass = task.mass if mass is None else mass
    grasp_force = task.grasp_force if grasp_force is None else grasp_force
    finger_friction = task.finger_friction if finger_friction is None else finger_friction
    mu_p = {name: p.friction for name, p in task.pushers.items()}
    wps = motion["waypoints"]
    ts = [w["t"] for w in wps]
    grip = [(w["gripper"][0], w["gripper"][1], math.radians(w["gripper"][2])) for w in wps]
    obj = [(w["object"][0], w["object"][1], math.radians(w["object"][2])) for w in wps]
    features = scene.features_of(motion)
    names = [f.get("name") or "ledge" for f in features]
    xml = scene.build(task, features, obj[0], grip[0], mass=mass,
                      grasp_force=grasp_force, finger_friction=finger_friction,
                      ledge_friction=mu_p[wps[0]["pusher"]], visual=video is not None)
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    body_obj = model.body("object").id
    body_palm = model.body("palm").id
    mocap = model.body("target").mocapid[0]
    model.actuator("squeeze_l").ctrlrange[:] = (-1e9, 1e9)
    squeeze = (model.actuator("squeeze_l").id, model.actuator("squeeze_r").id)

    def set_grasp(n):
        data.ctrl[squeeze[0]] = -n
        data.ctrl[squeeze[1]] = n

    set_grasp(grasp_force)
    tilt = math.radians(tilt_deg)
    world_gravity = (-9.81 * math.sin(tilt), 0.0, -9.81 * math.cos(tilt))
    model.opt.gravity[:] = world_gravity
    feature_geoms = [model.geom(scene.feature_geom(k)).id for k in range(len(features))]
    pairs_of = {names[k]: [p for p in range(model.npair) if model.pair_geom2[p] == g]
                for k, g in enumerate(feature_geoms)}
    pad_geoms = {model.geom("pad_l").id, model.geom("pad_r").id}
    finger_geoms = {model.geom(n).id for n in ("finger_l", "finger_r")
                    if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, n) >= 0}
    obj_geoms = {g for g in range(model.ngeom) if model.geom_bodyid[g] == body_obj}
    steps = max(1, round(CONTROL_PERIOD / model.opt.timestep))
    mujoco.mj_forward(model, data)
    recorder = None
    if video is not None:
        from . import video as vid

        lo = min(f["position"][0] - f["width"] / 2 for f in features)
        hi = max(f["position"][0] + f["width"] / 2 for f in features)
        top = max(f["position"][1] for f in features)
        reach = max(abs(o[1] - top) for o in obj) + 40.0
        center = (0.5 * (lo + hi) * 1e-3, (top + 0.4 * reach) * 1e-3)
        span = max(hi - lo + 80.0, 1.2 * reach) * 1e-3
        recorder = vid.Recorder(model, center=center, span=span, **video)

    def target(t):
        k = min(max(bisect.bisect_right(ts, t) - 1, 0), len(ts) - 2)
        span = ts[k + 1] - ts[k]
        a = 0.0 if span <= 0 else min(max((t - ts[k]) / span, 0.0), 1.0)
        g = tuple(grip[k][i] + a * (grip[k + 1][i] - grip[k][i]) for i in range(3))
        o = tuple(obj[k][i] + a * (obj[k + 1][i] - obj[k][i]) for i in range(3))
        return k, g, o

    def set_target(g):
        data.mocap_pos[mocap] = (g[0] * 1e-3, 0.0, g[1] * 1e-3)
        data.mocap_quat[mocap] = scene.quat_y(g[2])

    set_target(grip[0])
    if upright_gripper:
        model.opt.gravity[:] = (-9.81 * math.sin(grip[0][2]), 0.0, -9.81 * math.cos(grip[0][2]))
    for _ in range(round(SETTLE / CONTROL_PERIOD)):
        mujoco.mj_step(model, data, nstep=steps)

    result = Result(task.name, mass, grasp_force, finger_friction, goal=task.goal,
                    tilt_deg=tilt_deg, push_grasp_force=push_grasp_force)
    trace = {"t": [], "x": [], "z": [], "theta": [], "phase": []}
    segment = None
    seg_start_pose = None
    last_contact = {g: 0.0 for g in pad_geoms}
    theta_prev = None
    last_push_feature = None
    t = 0.0
    t_end = ts[-1] + HOLD
    while t <= t_end + 1e-12:
        k, g, o_plan = target(t)
        w = wps[min(k + 1, len(wps) - 1)] if t > 0 else wps[0]
        phase, pusher = w["phase"], w["pusher"]
        on = w.get("feature", names[0])
        if phase == "push":
            last_push_feature = on
        if phase == "push" and t <= ts[-1]:
            if segment is None or segment.pusher != pusher:
                if segment is not None:
                    segment.end = t
                segment = Segment(pusher, t, t, feature=on)
                result.segments.append(segment)
                seg_start_pose = None
                for kp in pairs_of.get(on, []):
                    model.pair_friction[kp, 0:2] = mu_p[pusher]
        elif segment is not None and phase != "push":
            segment.end = t
            segment = None
        set_target(g)
        if push_grasp_force is not None:
            set_grasp(push_grasp_force if phase == "push" else grasp_force)
        if upright_gripper:
            model.opt.gravity[:] = (-9.81 * math.sin(g[2]), 0.0, -9.81 * math.cos(g[2]))
        mujoco.mj_step(model, data, nstep=steps)
        t += CONTROL_PERIOD
        o = _pose_of(data, body_obj)
        if theta_prev is not None:
            o = (o[0], o[1], theta_prev + math.remainder(o[2] - theta_prev, 2 * math.pi))
        theta_prev = o[2]
        palm = _pose_of(data, body_palm)
        palm = (palm[0], palm[1], g[2] + math.remainder(palm[2] - g[2], 2 * math.pi))
        if segment is not None:
            segment.end = t
            if seg_start_pose is None:
                seg_start_pose = o
            segment.max_dx_mm = max(segment.max_dx_mm, abs(o[0] - seg_start_pose[0]))
            segment.max_dz_mm = max(segment.max_dz_mm, abs(o[1] - seg_start_pose[1]))
            segment.max_dtheta_deg = max(segment.max_dtheta_deg, abs(math.degrees(o[2] - seg_start_pose[2])))
        # Tracking: the object's pose in the grasp against the plan's.
        q = compose(inverse(palm), o)
        q_plan = compose(inverse(g), o_plan)
        err = math.hypot(q[0] - q_plan[0], q[1] - q_plan[1])
        err_deg = abs(math.degrees(math.remainder(q[2] - q_plan[2], 2 * math.pi)))
        result.max_tracking_error_mm = max(result.max_tracking_error_mm, err)
        if err > LOST_TRACKING_MM or err_deg > LOST_TRACKING_DEG:
            result.grasp_lost = True
        for c in data.contact[: data.ncon]:
            pair = {c.geom1, c.geom2}
            for pg in pad_geoms:
                if pg in pair and pair & obj_geoms:
                    last_contact[pg] = t
            for k, fg in enumerate(feature_geoms):
                if fg not in pair:
                    continue
                if pair & finger_geoms and result.finger_hit_ledge_s is None:
                    result.finger_hit_ledge_s = t
                # The object on a feature: only the push's own, during it,
                # the descent to it and the lift off it (which end and start
                # at contact); turns and approaches clear every feature.
                # A transfer's waypoints name the next push's pusher, so a
                # lift leaves the last push's feature.
                own = last_push_feature if phase == "lift" else on
                stray = names[k] != own or phase in ("turn", "approach")
                if pair & obj_geoms and stray and result.stray_touch is None:
                    result.stray_touch = {"t": t, "feature": names[k], "phase": phase}
        # Squeezing almost nothing during pushes (`push_grasp_force`), the
        # pads may lift off the faces for a moment; the object's pose in the
        # grasp (tracked above) is what tells a lost grasp then.
        if push_grasp_force is not None and phase == "push":
            for pg in pad_geoms:
                last_contact[pg] = t
        if any(t - last_contact[pg] > LOST_CONTACT_S for pg in pad_geoms):
            result.grasp_lost = True
        if recorder is not None:
            push_no = len(result.segments)
            what = (f"push {push_no}: pusher {pusher}" if phase == "push" and segment is not None
                    else f"{phase} (to pusher {pusher})")
            recorder.maybe(t, data, [f"{task.name}   t = {t:5.1f} s", what])
        if keep_trace:
            trace["t"].append(t)
            trace["x"].append(o[0])
            trace["z"].append(o[1])
            trace["theta"].append(math.degrees(o[2]))
            trace["phase"].append(phase)
    palm = _pose_of(data, body_palm)
    o = _pose_of(data, body_obj)
    q = compose(inverse(palm), o)
    result.final_in_grasp = (q[0], q[1], wrap_deg(math.degrees(q[2])))
    # Against the goal pose, or the goal region's box (any pose of it will do).
    result.final_error_mm, result.final_error_deg = task.goal_offset(q[0], q[1], math.degrees(q[2]))
    if keep_trace:
        result.trace = {k: np.asarray(v) if k != "phase" else v for k, v in trace.items()}
    if recorder is not None:
        result.video_frames = recorder.close()
    return result

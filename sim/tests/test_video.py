"""A video of the replay: MuJoCo's offscreen renderer (EGL), a short clip of
the T's first seconds; its frames differ as the motion goes on, and the
visual-only pads and fingers change nothing in the physics."""

import json
import pathlib
import subprocess

import numpy as np
import pytest
from PIL import Image, ImageSequence

from fixtureless_sim import replay
from fixtureless_sim.task import from_resolved
from fixtureless_sim.video import VideoError

ROOT = pathlib.Path(__file__).resolve().parents[2]
T = ROOT / "examples/tasks/t-shape.toml"


def _short_motion(exe, tmp, seconds=12.0):
    plan, motion = tmp / "t.json", tmp / "t-motion.json"
    subprocess.run([exe, "plan", str(T), "-o", str(plan)], check=True, capture_output=True)
    subprocess.run([exe, "execute", str(T), str(plan), "-o", str(motion)], check=True, capture_output=True)
    resolved = json.loads(subprocess.run([exe, "check", str(T), "--json"], check=True,
                                         capture_output=True, text=True).stdout)
    m = replay.load_motion(motion)
    m["waypoints"] = [w for w in m["waypoints"] if w["t"] <= seconds]
    return m, from_resolved(resolved, "t-shape")


def test_a_short_clip_renders_and_its_frames_differ(fixtureless_bin, tmp_path):
    motion, task = _short_motion(fixtureless_bin, tmp_path)
    out = tmp_path / "clip.gif"
    video = {"path": str(out), "width": 160, "height": 120, "fps": 10, "speed": 10.0}
    r = replay.replay(task, motion, video=video)
    assert out.is_file() and r.video_frames >= 10
    frames = [np.asarray(f.convert("RGB"), dtype=float) for f in ImageSequence.Iterator(Image.open(out))]
    assert len(frames) == r.video_frames
    assert frames[0].std() > 5.0, "a blank frame"
    assert np.abs(frames[0] - frames[-1]).mean() > 1.0, "the clip does not move"
    # The same replay without the video: the same numbers.
    plain = replay.replay(task, motion)
    assert plain.summary()["segments"] == r.summary()["segments"]
    assert plain.final_in_grasp == r.final_in_grasp


def test_a_video_needs_a_known_format(fixtureless_bin, tmp_path):
    motion, task = _short_motion(fixtureless_bin, tmp_path, seconds=3.0)
    with pytest.raises(VideoError, match=r"\.mp4 or \.gif"):
        replay.replay(task, motion, video={"path": str(tmp_path / "clip.avi")})

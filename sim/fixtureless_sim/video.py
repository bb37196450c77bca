"""A video of the replay: MuJoCo's offscreen renderer (EGL, or OSMesa with
``MUJOCO_GL=osmesa``), a side view of the grasp plane (x right, z up), the
ledge, the object, the pads and the fingers, and a caption of the current
push; frames encoded by imageio (MP4 through its bundled ffmpeg) or Pillow
(GIF)."""

from __future__ import annotations

import math
import os

import mujoco
import numpy as np


class VideoError(ValueError):
    """A video that cannot be made; the message names the flag or file."""


def _caption(frame, lines):
    from PIL import Image, ImageDraw

    img = Image.fromarray(frame)
    draw = ImageDraw.Draw(img)
    y = 6
    for line in lines:
        draw.rectangle([4, y - 2, 8 + 7 * len(line), y + 13], fill=(255, 255, 255))
        draw.text((8, y), line, fill=(20, 20, 20))
        y += 17
    return np.asarray(img)


class Recorder:
    """Frames of a replay at `fps` frames per second of video, the motion
    played `speed` times faster than real time; `close` writes the file and
    frees the renderer (it must be closed explicitly: an open GL context at
    interpreter shutdown raises)."""

    def __init__(self, model, path, width=640, height=480, fps=25, speed=5.0, center=(0.0, 0.0), span=0.2):
        path = str(path)
        if not (path.endswith(".mp4") or path.endswith(".gif")):
            raise VideoError(f"--video: {path}: the file must end in .mp4 or .gif")
        if not (fps > 0 and speed > 0):
            raise VideoError("--video: fps and speed must be > 0")
        self.path, self.fps, self.speed = path, fps, speed
        self.renderer = None
        try:
            self.renderer = mujoco.Renderer(model, height, width)
        except Exception as e:  # no GL: say which backend and how to get one
            raise VideoError(
                f"--video: MuJoCo cannot render offscreen with MUJOCO_GL={os.environ.get('MUJOCO_GL')}: {e}; "
                "install Debian's libegl1 and libegl-mesa0 (EGL) or libosmesa6 and set MUJOCO_GL=osmesa"
            ) from None
        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.camera.lookat[:] = (center[0], 0.0, center[1])
        self.camera.azimuth = 90.0  # looking along +y: x right, z up
        self.camera.elevation = 0.0
        fov = math.radians(model.vis.global_.fovy)
        self.camera.distance = 0.5 * span / math.tan(0.5 * fov) * 1.15
        self.option = mujoco.MjvOption()
        self.option.geomgroup[:] = (1, 1, 1, 0, 1, 1)  # group 3: the pads' contact spheres
        self.frames = []
        self.next_t = 0.0

    def maybe(self, t, data, caption):
        """Captures a frame when the motion time `t` (s) has reached the next
        one's."""
        if t + 1e-12 < self.next_t:
            return
        self.next_t += self.speed / self.fps
        self.renderer.update_scene(data, camera=self.camera, scene_option=self.option)
        self.frames.append(_caption(self.renderer.render(), caption))

    def close(self):
        """Writes the file (at least two frames) and frees the renderer."""
        if self.renderer is not None:
            self.renderer.close()
            self.renderer = None
        if len(self.frames) < 2:
            raise VideoError(f"--video: {self.path}: the motion is too short for a video")
        if self.path.endswith(".gif"):
            from PIL import Image

            imgs = [Image.fromarray(f) for f in self.frames]
            imgs[0].save(self.path, save_all=True, append_images=imgs[1:], duration=round(1000 / self.fps), loop=0)
        else:
            import imageio.v2 as imageio

            with imageio.get_writer(self.path, fps=self.fps, codec="libx264", quality=7,
                                    macro_block_size=1) as w:
                for f in self.frames:
                    w.append_data(f)
        return len(self.frames)

"""MuJoCo replay of fixtureless plans.

Builds an MJCF scene from a fixtureless task (the object's polygon extruded
by its thickness, split into convex pieces; the ledge as a fixed box; two
finger pads pressing with a constant grasp force on a gravity-compensated
palm welded to a mocap target) and replays the gripper motion written by
``fixtureless execute`` open loop, and renders it to a video (``video``).

MuJoCo chooses its OpenGL backend when first imported; unless
``MUJOCO_GL`` says otherwise, this package asks for EGL, which renders
offscreen without a display (Debian's ``libegl1``, ``libegl-mesa0``).
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")

__all__ = ["geometry", "task", "scene", "replay", "video"]

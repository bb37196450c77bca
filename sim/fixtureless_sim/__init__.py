"""MuJoCo replay of fixtureless plans.

Builds an MJCF scene from a fixtureless task (the object's polygon extruded
by its thickness, split into convex pieces; the ledge as a fixed box; two
finger pads pressing with a constant grasp force on a gravity-compensated
palm welded to a mocap target) and replays the gripper motion written by
``fixtureless execute`` open loop.
"""

__all__ = ["geometry", "task", "scene", "replay"]

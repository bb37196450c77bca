"""The pads' contacts in the scene (scene.py): a push that turns the part far
in the grasp must hold as the planner's rigid Coulomb model says.

A family key (`bench --random 48 --random-seed 2`, part 15; kept in
`data/` with its seed-1 plan) turns 100° in the grasp over two pushes of
its head's top face, a 27 mm face flat on the ledge (pusher friction 0.76,
`sweep`'s worst margin over the grasp range 0.02). With the pads' contacts
softer than the ledge's (solimp 0.9/0.95) MuJoCo's regularised friction
at the sliding pads crept the key 0.77 mm along the ledge in that segment
(1.3 mm at a 60 N grasp, 0.40 mm with the pusher's friction raised to 1.2:
not a matter of the friction margin); with stiffer pad contacts it stays
within 0.03 mm. The replay stops after that segment (the first lift)."""

import json
import pathlib
import subprocess

from fixtureless_sim import replay
from fixtureless_sim.task import from_resolved

DATA = pathlib.Path(__file__).resolve().parent / "data"


def test_a_long_turn_in_the_grasp_sticks_on_the_ledge(fixtureless_bin, tmp_path):
    task, plan, motion = DATA / "key-2-15.toml", DATA / "key-2-15.plan.json", tmp_path / "m.json"
    subprocess.run([fixtureless_bin, "execute", str(task), str(plan), "-o", str(motion)],
                   check=True, capture_output=True)
    m = replay.load_motion(motion)
    phases = [w["phase"] for w in m["waypoints"]]
    first_lift = phases.index("lift", phases.index("push"))
    m["waypoints"] = m["waypoints"][: first_lift + 1]
    resolved = json.loads(subprocess.run([fixtureless_bin, "check", str(task), "--json"], check=True,
                                         capture_output=True, text=True).stdout)
    r = replay.replay(from_resolved(resolved, str(task)), m)
    [turn] = r.segments
    assert turn.pusher == "face-15"
    assert turn.end - turn.start > 10.0  # the whole turn was replayed
    assert not r.grasp_lost
    assert turn.max_dx_mm < 0.2, turn
    assert turn.max_dz_mm < 0.1, turn

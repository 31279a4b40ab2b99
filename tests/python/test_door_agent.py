# SPDX-License-Identifier: MIT
"""tools/door_agent.py's Fig 5.5 state machine for the three kinds, fed Measures made here (the
7.4 test in test_iwsimd.py runs the normal door against the server)."""
import math
import os
import sys
import xml.etree.ElementTree as ET

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import door_agent  # noqa: E402


def args(kind, **over):
    a = door_agent.argparse.Namespace(
        id=1, x=5.0, y=4.0, dir=0.0, kind=kind, width=1.0, depth=0.1, direction=1, power=0.15,
        detect=2.0, keep=0.3, hold=5.0, wait=1.0, travel=1.0, cycles=-1, log=None, server="")
    for k, v in over.items():
        setattr(a, k, v)
    return a


def measures(time, left, right, near=None, collision=False):
    """A Measures with the door's two sonars (near: metres to something, else no echo)."""
    sensors = "".join('<IRSensor Id="%d" Value="%s"%s/>' % (
        k, near if near is not None else 0, "" if near is not None else ' Status="NoEcho"')
        for k in range(2))
    return ET.fromstring('<Measures Time="%d"><Sensors Collision="%s">%s<Encoders Left="%d" '
                         'Right="%d"/></Sensors></Measures>'
                         % (time, "Yes" if collision else "No", sensors, left, right))


class Leaf:
    """The door's wheels, integrated as the server would (ticks from the commanded powers)."""

    def __init__(self, door):
        self.door, self.travel = door, [0.0, 0.0]
        self.per_tick = door.per_tick

    def run(self, cycles, t0, near_for=lambda t: None, collide_at=()):
        changes, powers = [], []
        for t in range(t0, t0 + cycles):
            ticks = [int(math.floor(x / self.per_tick)) for x in self.travel]
            l, r, change, _ = self.door.step(measures(t, ticks[0], ticks[1], near_for(t), t in collide_at))
            if change:
                changes.append((t, change))
            powers.append((l, r))
            # 0.15 full power -> 0.5 m/s (MaxSpeed), 0.1 s cycles
            self.travel[0] += l / 0.15 * 0.5 * 0.1
            self.travel[1] += r / 0.15 * 0.5 * 0.1
        return changes, powers


@pytest.mark.parametrize("kind", ["normal", "sliding", "revolving"])
def test_each_kind_opens_holds_closes_and_moves_its_own_way(kind):
    door = door_agent.Door(args(kind), 0.1)
    leaf = Leaf(door)
    changes, powers = leaf.run(600, 0, near_for=lambda t: 1.0 if t < 20 else None)
    assert [c for _, c in changes] == ["opening", "open", "closing", "closed"]
    (t_open, _), (t_closing, _) = changes[1], changes[2]
    # The hold (5 s, 50 cycles) runs from the later of reaching open and the last sighting (t = 19).
    assert t_closing == max(t_open, 19) + 50
    moving = [p for p in powers if p != (0.0, 0.0)]
    if kind == "sliding":
        assert all(l == r for l, r in moving)  # along itself
    else:
        assert all(l == -r for l, r in moving)  # turning
    # Open means a quarter turn (or the travel) as the encoders measured it, and closed is back.
    full = 1.0 if kind == "sliding" else math.pi / 2
    l_m, r_m = leaf.travel
    assert abs((0.5 * (l_m + r_m) if kind == "sliding" else (r_m - l_m) / 0.1)) < 0.05 * full
    registration = door_agent.registration(args(kind))
    com = ET.fromstring(registration).get("COM")
    assert com == ("0.99" if kind == "normal" else "0.5")


def test_a_collision_pauses_the_leaf_for_the_wait_then_it_resumes():
    door = door_agent.Door(args("normal", wait=1.0), 0.1)
    leaf = Leaf(door)
    _, powers = leaf.run(30, 0, near_for=lambda t: 1.0, collide_at={5})
    assert powers[4] != (0.0, 0.0)
    assert all(p == (0.0, 0.0) for p in powers[5:15])  # paused 1 s
    assert powers[15] != (0.0, 0.0)  # and resumes


def test_something_at_the_leaf_while_closing_opens_it_again():
    """A moving leaf reacts only to what is within --keep (0.3 m): a sighting at 1 m while closing
    is ignored, one at 0.2 m reopens it."""
    door = door_agent.Door(args("normal", hold=1.0), 0.1)
    leaf = Leaf(door)
    changes, _ = leaf.run(200, 0, near_for=lambda t: 1.0 if t < 5 or 26 <= t < 28 else (0.2 if 30 <= t < 32 else None))
    assert changes[:4] == [(0, "opening"), (14, "open"), (24, "closing"), (30, "opening")]

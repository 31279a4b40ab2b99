# SPDX-License-Identifier: MIT
"""Writes the LCM fuzz target's seeds (one well-formed message of each type, and a small capture)
and its regressions (the messages that crashed the generated decoders). Run once; the files are
committed: python3 tests/fuzz/make_lcm_seeds.py build/lcmgen/python"""
import os
import struct
import sys

sys.path.insert(0, sys.argv[1])
import lcm  # noqa: E402
import iwsim as t  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
seeds, regressions = os.path.join(here, "seeds", "lcm"), os.path.join(here, "regressions", "lcm")


def msg(cls, **fields):
    m = cls()
    for k, v in fields.items():
        setattr(m, k, v)
    return m.encode()


samples = {
    "pose": msg(t.pose_t, utime=1, robot=1, x=1.5, y=2.5, dir=0.5, v=0.1, omega=0.2, collision=0, collisions=0),
    "motors": msg(t.motor_cmd_t, utime=1, robot=1, left=0.5, right=-0.5, enable=1),
    "proximity": msg(t.proximity_t, utime=1, robot=1, count=2, kind=[0, 1], status=[0, 2], value=[1200, 7]),
    "status": msg(t.status_t, utime=1, robot=1, mode="augmented", flags=1, faults=0, cycles=3),
    "frame": msg(t.frame_t, utime=1, robot=1, port="boards", direction=0, length=3, data=[1, 2, 0]),
    "register": msg(t.register_t, utime=0, robot=3, session=42, xml='<Robot Id="3"/>'),
    "registered": msg(t.registered_t, utime=0, robot=3, session=42, ok=1, reason="", x=1, y=2, dir=0, cycle_ms=50),
    "drive": msg(t.drive_t, utime=1, robot=3, session=42, cycle=0, kind=0, left=0.5, right=0.5, x=0, y=0, dir=0),
    "world_report": msg(t.world_report_t, utime=1, robot=3, cycle=1, x=1, y=2, dir=0, encoders=[1, 2],
                        collision=0, collisions=0, count=1, kind=[0], status=[0], value=[500]),
}
os.makedirs(seeds, exist_ok=True)
os.makedirs(regressions, exist_ok=True)
for name, data in samples.items():
    open(os.path.join(seeds, name + ".lcm"), "wb").write(data)
cap = os.path.join(seeds, "capture.lcmlog")
log = lcm.EventLog(cap, "w", overwrite=True)
for k, (ch, name) in enumerate([("IWSIM/1/FRAME", "frame"), ("IWSIM/1/PROXIMITY_VIRTUAL", "proximity"),
                                ("IWSIM/1/POSE", "pose"), ("IWSIM/1/STATUS", "status")]):
    log.write_event(k * 100000, ch, samples[name])
log.close()


def with_int32(data, at, value):
    return data[:at] + struct.pack(">i", value) + data[at + 4:]


bad = {
    "register_string_length_minus_1": with_int32(samples["register"], 28, -1),
    "world_report_count_minus_1": with_int32(samples["world_report"], 65, -1),
    "proximity_count_minus_1": with_int32(samples["proximity"], 20, -1),
    "frame_length_minus_1": with_int32(samples["frame"], 8 + 8 + 4 + 4 + len("boards") + 1 + 1, -1),
}
for name, data in bad.items():
    open(os.path.join(regressions, name + ".lcm"), "wb").write(data)
capture = open(cap, "rb").read()
open(os.path.join(regressions, "capture_datalen_huge.lcmlog"), "wb").write(
    with_int32(capture, 24, 0x7FFFFFFF))
open(os.path.join(regressions, "capture_channel_minus_1.lcmlog"), "wb").write(
    with_int32(capture, 20, -1))

# SPDX-License-Identifier: MIT
"""tools/log2mcap: a run log and a bridge capture as MCAP with Foxglove's schemas, read back with
the mcap reader (protobuf messages decoded from the schemas the file carries)."""
import json
import math
import os
import subprocess
import sys

import pytest

import iwsimd_harness
import viewer_harness as vh

SLALOM = "maps/scenarios/liacc_slalom.xml"
LOG2MCAP = vh.ROOT / "tools" / "log2mcap.py"


def convert(*args):
    return subprocess.run([sys.executable, LOG2MCAP, "--iwsim", os.environ["IWSIM"], *map(str, args)],
                          capture_output=True, text=True, timeout=120)


def read(path):
    from mcap.reader import make_reader
    from mcap_protobuf.decoder import DecoderFactory
    out = {}
    with open(path, "rb") as f:
        r = make_reader(f, decoder_factories=[DecoderFactory()])
        for schema, channel, message in r.iter_messages():
            if channel.message_encoding == "protobuf":
                decoded = DecoderFactory().decoder_for("protobuf", schema)(message.data)
            else:
                decoded = json.loads(message.data)
            out.setdefault(channel.topic, []).append((schema.name, message.log_time, decoded))
    return out


def test_a_run_log_becomes_scene_updates_poses_and_plottable_readings(root, tmp_path, iwsim):
    log = tmp_path / "slalom.csv"
    iwsim("run", root / SLALOM, "--quiet", "--log", log, check=0)
    rows = [line.split(",") for line in log.read_text().splitlines()]
    col = {h: i for i, h in enumerate(rows[0])}
    rows = rows[1:]
    out = tmp_path / "slalom.mcap"
    p = convert("--scenario", root / SLALOM, log, out)
    assert p.returncode == 0, p.stderr
    topics = read(out)
    assert set(topics) == {"/map", "/robots", "/robot/1/pose", "/robot/1/sensors", "/robot/1/motors"}
    assert topics["/map"][0][0] == "foxglove.SceneUpdate" and topics["/robot/1/pose"][0][0] == "foxglove.PoseInFrame"
    info = json.loads(iwsim("scenario", "info", root / SLALOM, "--json", check=0).stdout)
    (walls, lab, checkpoints) = topics["/map"][0][2].entities
    assert len(walls.triangles) == len(info["map"]["walls"]) and len(checkpoints.cylinders) == 2
    poses = topics["/robot/1/pose"]
    assert len(poses) == len(rows) == len(topics["/robots"])
    for k in (0, 123, len(rows) - 1):
        _, t_ns, pose = poses[k]
        r = rows[k]
        assert t_ns == round(float(r[col["t"]]) * 1e9) and pose.frame_id == "world"
        assert pose.pose.position.x == float(r[col["x"]]) and pose.pose.position.y == float(r[col["y"]])
        q = pose.pose.orientation
        assert math.degrees(2 * math.atan2(q.z, q.w)) == pytest.approx(float(r[col["dir_deg"]]), abs=1e-9)
        s = topics["/robot/1/sensors"][k][2]
        assert s["s0"] == float(r[col["s0_value"]]) and s["s7"] == float(r[col["s7_value"]])
        body = topics["/robots"][k][2].entities[0]
        assert body.id == "robot/1" and body.cubes[0].size.x == 1.04 and body.cubes[0].size.y == 0.66
        # the cube's centre is (COM - 0.5) x Width ahead of the centre of movement
        a = math.radians(float(r[col["dir_deg"]]))
        assert abs(body.cubes[0].pose.position.x - (float(r[col["x"]]) + math.cos(a) * 0.31 * 1.04)) < 1e-9
    assert topics["/robot/1/motors"][200][2]["left"] == float(rows[200][col["motor_left"]])


def test_a_bridge_capture_converts_and_bad_input_is_refused(root, tmp_path):
    import test_bridge
    cap = tmp_path / "run.lcmlog"
    test_bridge.run_lockstep(root, tmp_path, 40, "--capture", str(cap))
    out = tmp_path / "cap.mcap"
    p = convert("--scenario", root / SLALOM, cap, out)
    assert p.returncode == 0, p.stderr
    topics = read(out)
    lcm, types = iwsimd_harness.lcm_types()
    poses = [types.pose_t.decode(e.data) for e in lcm.EventLog(str(cap), "r") if e.channel == "IWSIM/1/POSE"]
    assert [m[2].pose.position.x for m in topics["/robot/1/pose"]] == [q.x for q in poses]
    bad = tmp_path / "bad.csv"
    bad.write_text("t,robot,x,y,dir_deg\n0,1,nan,1,0\n")
    p = convert("--scenario", root / SLALOM, bad, tmp_path / "x.mcap")
    assert p.returncode == 2 and "%s:2:" % bad in p.stderr and not (tmp_path / "x.mcap").exists()

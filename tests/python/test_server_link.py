# SPDX-License-Identifier: MIT
"""iwbridge with the world server (iwsimd) over LCM as its virtual world (`--server CHAIR.xml`).

LCM multicast runs only inside a private network namespace each test creates (DESIGN.md's network
rule): the server, the bridges, the chair emulator and the firmware all run inside it."""
import json
import os
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "tools"))
import iwproto  # noqa: E402

URL = "udpm://239.255.76.67:7667?ttl=0"
GRID = "tests/data/server/liacc_grid.xml"
SLALOM = "maps/scenarios/liacc_slalom.xml"
AUG_REAL = "maps/scenarios/augmented_real.xml"
AUG_VIRTUAL = "maps/scenarios/augmented_virtual.xml"


def lcm_types():
    sys.path.insert(0, os.environ["IWSIM_LCM_PYTHON"])
    import lcm
    import iwsim as types
    return lcm, types


def tools():
    return os.environ["IWSIM"], os.environ["IWBRIDGE"], os.environ["IWFW_SERIAL"], os.environ["IWSIMD"]


def wait_for(path):
    return f"for i in $(seq 200); do [ -e {path} ] && break; sleep 0.05; done; [ -e {path} ]"


def in_namespace(script, timeout=120):
    """Runs a shell script inside a new network namespace with loopback multicast."""
    # Whatever the script leaves running (a failure midway) goes with it.
    body = ("set -e\ntrap 'kill $(jobs -p) 2>/dev/null || true' EXIT\n"
            "ip link set lo up\nip route add 224.0.0.0/4 dev lo\n" + script)
    p = subprocess.run(["unshare", "-n", "sh", "-c", body], capture_output=True, text=True,
                       timeout=timeout)
    assert p.returncode == 0, p.stdout + p.stderr
    return p


def params(iwsim, root, scenario):
    return subprocess.run([iwsim, "params", str(root / scenario), "1"], capture_output=True,
                          text=True, check=True).stdout.strip()


def virtual_run(root, tmp, cycles):
    """The avoid firmware over the pty, iwbridge in virtual lockstep mode, its chair in iwsimd's
    world (the IW_LIACC corridor, no noise)."""
    iwsim, bridge, serial, iwsimd = tools()
    link = tmp / "boards"
    in_namespace(f"""
{iwsimd} --lab {root / 'maps/IW_LIACC.xml'} --grid {root / GRID} --lcm '{URL}' --lockstep --autostart \
    --no-noise --cycle-ms 100 --agent-timeout-ms 20000 --cycles {cycles + 1} --json \
    > {tmp / 'server.json'} 2> {tmp / 'server.err'} &
S=$!
{bridge} --mode virtual --server {root / 'tests/data/robots/prototype.xml'} --lcm '{URL}' --pty {link} \
    --lockstep --server-timeout-ms 20000 --json > {tmp / 'bridge.json'} 2> {tmp / 'bridge.err'} &
B=$!
{wait_for(link)}
{serial} --tty {link} --firmware avoid --params '{params(iwsim, root, SLALOM)}' --cycles {cycles} 2> /dev/null
wait $B
# The server ends on its own right after the step of the last command, so the firmware's closing
# "motors off" (which may or may not have reached it before a kill) is not in the final state.
wait $S
""")
    return json.loads((tmp / "server.json").read_text()), json.loads((tmp / "bridge.json").read_text())


def test_virtual_lockstep_through_the_world_server_matches_the_in_process_run(root, tmp_path):
    iwsim = tools()[0]
    runs = []
    for k in range(2):
        (tmp_path / str(k)).mkdir()
        runs.append(virtual_run(root, tmp_path / str(k), 300))
    server, bridge = runs[0]
    assert bridge["cycles"] == 300 and bridge["crc_errors"] == 0 and bridge["collisions"] == 0
    # One step at registration (as for a UDP agent), then one per control cycle; nothing lost.
    assert server["cycles"] == 301 and server["lcm_drives"] == 300 and server["lockstep_timeouts"] == 0
    assert server["lcm_registrations"] == 1 and server["spoofed"] == 0
    # The same world in-process (tests/data/server/liacc_corridor.xml): the same trajectory, bit
    # for bit, although every reading and command crossed LCM.
    inproc = json.loads(subprocess.run(
        [iwsim, "run", str(root / "tests/data/server/liacc_corridor.xml"), "--cycles", "300", "--json"],
        capture_output=True, text=True, check=True).stdout)["robots"][0]
    assert bridge["x"] == inproc["final"]["x"] and bridge["y"] == inproc["final"]["y"]
    assert bridge["x"] > 17  # it did drive down the corridor
    # Lockstep over a network bus repeats: the same final hash in the server.
    assert runs[1][0]["hash"] == server["hash"] and runs[1][1] == bridge


def test_augmented_through_the_world_server_matches_the_in_process_virtual_world(root, tmp_path):
    """The chair emulator plays the real boards (obstacle A, sonar noise, slip); obstacle B exists
    only in iwsimd's world (tests/data/server/box_b.xml), where the chair is a Real robot placed by
    its odometry. The run must be the one with the bridge's in-process virtual world, bit for bit."""
    lcm, types = lcm_types()
    iwsim, bridge, serial, iwsimd = tools()
    rb, ctl, cap = tmp_path / "rb", tmp_path / "ctl", tmp_path / "aug.lcmlog"
    fw = f"{serial} --tty {ctl} --firmware avoid --params '{params(iwsim, root, AUG_VIRTUAL)}' --cycles 900 2> /dev/null"
    emulator = f"{bridge} --mode virtual --world {root / AUG_REAL} --pty {rb} --lockstep --json"
    in_namespace(f"""
{emulator} > {tmp_path / 'emu_server.json'} 2> /dev/null &
E=$!
{iwsimd} --scenario {root / 'tests/data/server/box_b.xml'} --grid {root / GRID} --lcm '{URL}' \
    --lockstep --autostart --agent-timeout-ms 20000 --json > {tmp_path / 'server.json'} 2> {tmp_path / 'server.err'} &
S=$!
{wait_for(rb)}
{bridge} --mode augmented --server {root / 'tests/data/robots/real_chair.xml'} --boards {rb} \
    --lcm '{URL}' --pty {ctl} --lockstep --server-timeout-ms 20000 --capture {cap} --json > {tmp_path / 'aug_server.json'} 2> {tmp_path / 'aug.err'} &
A=$!
{wait_for(ctl)}
{fw}
wait $A; wait $E
kill $S; wait $S || true
rm -f {rb} {ctl}
{emulator} > {tmp_path / 'emu_local.json'} 2> /dev/null &
E=$!
{wait_for(rb)}
{bridge} --mode augmented --world {root / AUG_VIRTUAL} --boards {rb} --pty {ctl} --lockstep --json \
    > {tmp_path / 'aug_local.json'} 2> /dev/null &
A=$!
{wait_for(ctl)}
{fw}
wait $A; wait $E
""", timeout=240)
    read = lambda name: json.loads((tmp_path / name).read_text())
    emu_server, emu_local = read("emu_server.json"), read("emu_local.json")
    aug_server, aug_local = read("aug_server.json"), read("aug_local.json")
    server = read("server.json")
    # The real chair's ground truth (the emulator's world) is the same run, hash for hash.
    assert emu_server["cycles"] == 900 and emu_server["collisions"] == 0
    assert emu_server["hash"] == emu_local["hash"]
    assert aug_server["x"] == aug_local["x"] and aug_server["y"] == aug_local["y"]
    assert aug_server["hash"] is None  # the world is the server's
    assert server["lcm_drives"] == 900 and server["lockstep_timeouts"] == 0
    assert abs(emu_server["x"] - 20.0) < 0.6  # past obstacle B, which only the server has
    # The capture holds what came from the server (WORLD reports) and the merge of every cycle.
    rows, merged, reports = {}, 0, 0
    for e in lcm.EventLog(str(cap), "r"):
        name = e.channel.rsplit("/", 1)[1]
        if name == "WORLD":
            reports += 1
        if name in ("PROXIMITY_REAL", "PROXIMITY_VIRTUAL", "PROXIMITY"):
            p = types.proximity_t.decode(e.data)
            rows[name] = [(p.kind[k], p.status[k], p.value[k]) for k in range(p.count)]
            if name == "PROXIMITY":
                real, virt = rows["PROXIMITY_REAL"], rows["PROXIMITY_VIRTUAL"]
                assert len(virt) == len(real) == 8
                for k, got in enumerate(rows["PROXIMITY"]):
                    assert got == iwproto.merge(real[k], True, virt[k], True), (merged, k)
                merged += 1
    assert merged == 901 and reports >= 901
    rep = subprocess.run([bridge, "replay", str(cap)], capture_output=True, text=True, timeout=60)
    assert rep.returncode == 0 and "identical" in rep.stdout, rep.stdout + rep.stderr


def test_a_second_bridge_for_a_taken_robot_is_refused(root, tmp_path):
    iwsim, bridge, serial, iwsimd = tools()
    chair = root / "tests/data/robots/prototype.xml"
    p = in_namespace(f"""
{iwsimd} --lab {root / 'maps/IW_LIACC.xml'} --grid {root / GRID} --lcm '{URL}' --json \
    > {tmp_path / 'server.json'} 2> /dev/null &
S=$!
{bridge} --mode virtual --server {chair} --lcm '{URL}' --pty {tmp_path / 'one'} 2> {tmp_path / 'one.err'} &
B=$!
{wait_for(tmp_path / 'one')}
set +e
{bridge} --mode virtual --server {chair} --lcm '{URL}' --pty {tmp_path / 'two'} 2> {tmp_path / 'two.err'}
echo "second: $?"
{bridge} --mode virtual --server {chair} --lcm 'file://{tmp_path / 'x.log'}?mode=w' --pty {tmp_path / 'three'} 2> {tmp_path / 'three.err'}
echo "file: $?"
kill $B $S; wait $B; wait $S
""")
    assert "second: 2" in p.stdout
    assert "refused robot 1: Id 1 is taken" in (tmp_path / "two.err").read_text()
    assert "file: 1" in p.stdout and "not a file" in (tmp_path / "three.err").read_text()
    server = json.loads((tmp_path / "server.json").read_text())
    assert server["lcm_registrations"] == 1 and server["refused"] == 1
    assert not (tmp_path / "two").exists()  # refused before it made a pty


STALE_SCRIPT = """
import json, os, signal, subprocess, sys
sys.path.insert(0, {tests!r})
from test_bridge import Client, launch
import iwproto
import pathlib
link = pathlib.Path({link!r})
srv = subprocess.Popen({server!r}, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
br = launch({bridge!r}, link)
c = Client(link)
c.send(iwproto.HELLO, major=1, minor=0, board=0)
seen = {{"fresh": 0, "stale": 0, "stale_valid_readings": 0, "back": 0}}
def cycle():
    c.send(iwproto.MOTORS, left=2000, right=2000, enable=1)
    rs = c.read_until_status(timeout=3.0)
    prox = [m for m in rs if m.type == iwproto.PROXIMITY][-1].channels
    return rs[-1].fields["flags"] & 2, prox
for _ in range(10):
    stale, prox = cycle()
    seen["fresh"] += not stale and any(ch[1] != 2 for ch in prox)
srv.send_signal(signal.SIGSTOP)  # the world server stops answering
for _ in range(40):
    stale, prox = cycle()
    if stale:
        seen["stale"] += 1
        seen["stale_valid_readings"] += sum(ch[1] != 2 for ch in prox)
        if seen["stale"] == 3:
            break
srv.send_signal(signal.SIGCONT)
for _ in range(60):
    stale, prox = cycle()
    if not stale:
        seen["back"] = 1
        break
c.close()
br.send_signal(signal.SIGTERM)
seen["bridge_err"] = br.communicate(timeout=30)[1]
srv.send_signal(signal.SIGTERM)
srv.communicate(timeout=30)
print(json.dumps(seen))
"""


def test_real_time_a_silent_world_server_makes_the_virtual_data_stale_then_fresh(root, tmp_path):
    """Real time: the server's reports pace the cycles. The server stopped (SIGSTOP): within five
    cycles the bridge keeps sending report sets at the cycle's pace, flagged "virtual data stale",
    with every proximity reading invalid (nothing vouches for a clear way); it recovers when the
    server runs again."""
    iwsim, bridge, serial, iwsimd = tools()
    link = tmp_path / "boards"
    script = tmp_path / "stale.py"
    script.write_text(STALE_SCRIPT.format(
        tests=str(root / "tests/python"), link=str(link),
        server=[iwsimd, "--lab", str(root / "maps/IW_LIACC.xml"), "--grid", str(root / GRID),
                "--lcm", URL, "--autostart", "--cycle-ms", "50", "--json"],
        bridge=[bridge, "--mode", "virtual", "--server", str(root / "tests/data/robots/prototype.xml"),
                "--lcm", URL, "--pty", str(link), "--json"]))
    env = f"IWSIM_LCM_PYTHON={os.environ['IWSIM_LCM_PYTHON']} IWSIM={iwsim} IWBRIDGE={bridge} IWFW_SERIAL={serial}"
    p = in_namespace(f"{env} {sys.executable} {script}")
    seen = json.loads(p.stdout.strip().splitlines()[-1])
    assert seen["fresh"] == 10 and seen["stale"] == 3 and seen["stale_valid_readings"] == 0
    assert seen["back"] == 1
    assert "world server is silent" in seen["bridge_err"] and "answers again" in seen["bridge_err"]

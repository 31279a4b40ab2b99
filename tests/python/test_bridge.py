# SPDX-License-Identifier: MIT
"""iwbridge in virtual mode over a real pty, in lockstep, with the avoid firmware linked against the
HAL's serial backend: the slalom is driven from outside the simulator's process and must give the
in-process run's trajectory bit for bit."""
import json
import os
import subprocess
import time

SLALOM = "maps/scenarios/liacc_slalom.xml"


def tools():
    return os.environ["IWSIM"], os.environ["IWBRIDGE"], os.environ["IWFW_SERIAL"]


def start_bridge(bridge, root, link, *extra, lockstep=True):
    p = subprocess.Popen([bridge, "--mode", "virtual", "--world", str(root / SLALOM), "--pty", str(link),
                          *(["--lockstep"] if lockstep else []), "--json", *extra], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    for _ in range(100):
        if link.exists():
            return p
        time.sleep(0.05)
    p.kill()
    raise AssertionError("iwbridge made no pty: " + p.communicate()[1])


def test_slalom_over_the_pty_matches_the_in_process_run(root, tmp_path):
    iwsim, bridge, serial = tools()
    link = tmp_path / "boards"
    b = start_bridge(bridge, root, link)
    params = subprocess.run([iwsim, "params", str(root / SLALOM), "1"], capture_output=True,
                            text=True, check=True).stdout.strip()
    fw = subprocess.run([serial, "--tty", str(link), "--firmware", "avoid", "--params", params,
                         "--cycles", "700"], capture_output=True, text=True, timeout=120)
    assert fw.returncode == 0, fw.stderr
    out, err = b.communicate(timeout=30)
    assert b.returncode == 0, err
    over_pty = json.loads(out)
    assert over_pty["cycles"] == 700 and over_pty["crc_errors"] == 0 and over_pty["garbage_bytes"] == 0
    assert over_pty["collisions"] == 0
    inproc = json.loads(subprocess.run([iwsim, "run", str(root / SLALOM), "--cycles", "700", "--json"],
                                       capture_output=True, text=True, check=True).stdout)
    assert inproc["robots"][0]["reached_all"] and inproc["robots"][0]["collisions"] == 0
    assert over_pty["hash"] == inproc["hash"]
    assert over_pty["x"] == inproc["robots"][0]["final"]["x"]
    assert not link.exists()  # the bridge removes its link


def test_bridge_refuses_what_it_cannot_do_yet():
    _, bridge, _ = tools()
    for mode in ("augmented", "real"):
        p = subprocess.run([bridge, "--mode", mode], capture_output=True, text=True, timeout=30)
        assert p.returncode == 2 and "iwbridge: only --mode virtual" in p.stderr


class Client:
    """Control software on the pty, speaking the boards' protocol (tools/iwproto.py)."""

    def __init__(self, link):
        import termios
        import tty
        self.fd = os.open(str(link), os.O_RDWR | os.O_NOCTTY)
        tty.setraw(self.fd, termios.TCSANOW)
        self.dec, self.seq, self.pending = iwproto.Decoder(), 0, []

    def send(self, mtype, **fields):
        os.write(self.fd, iwproto.encode(iwproto.Message(mtype, self.seq, fields)))
        self.seq += 1

    def read_until_status(self, timeout=5.0):
        """Messages up to and including the next STATUS (the end of a report set)."""
        import select
        end, out = time.monotonic() + timeout, []
        while True:
            while self.pending:
                m = self.pending.pop(0)
                out.append(m)
                if m.type == iwproto.STATUS:
                    return out
            left = end - time.monotonic()
            assert left > 0, "no STATUS from the bridge; had %d messages" % len(out)
            if select.select([self.fd], [], [], left)[0]:
                self.pending += self.dec.feed(os.read(self.fd, 4096))

    def close(self):
        os.close(self.fd)


import sys  # noqa: E402

sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[2] / "tools"))
import iwproto  # noqa: E402


def test_watchdog_zeroes_the_motors_when_the_control_software_goes_silent(root, tmp_path):
    _, bridge, _ = tools()
    link = tmp_path / "boards"
    b = start_bridge(bridge, root, link, "--watchdog-ms", "250", lockstep=False)
    c = Client(link)
    c.send(iwproto.HELLO, major=1, minor=0, board=0)
    for _ in range(10):  # one second of driving at half power
        c.send(iwproto.MOTORS, left=5000, right=5000, enable=1)
        sets = c.read_until_status()
        assert sets[-1].fields["faults"] & 1 == 0
    last_command_t = sets[-1].fields["time"]  # boards' time just before the last command
    fault_t, ticks = None, []
    for _ in range(25):  # silence: 2.5 s of reports
        rs = c.read_until_status()
        status = rs[-1].fields
        ticks += [m.fields["left"] for m in rs if m.type == iwproto.ENCODERS]
        if fault_t is None and status["faults"] & 1:
            fault_t = status["time"]
            assert status["flags"] & 1 == 0  # motors not enabled
    assert fault_t is not None
    # Within the timeout plus one cycle of the last command, which came at most a cycle after the
    # report set read just before it.
    assert fault_t - last_command_t <= 250000 + 100000 + 100000
    assert ticks[-1] == ticks[-6] and ticks[-1] > 0  # the chair moved, and has come to rest
    cleared = False
    for _ in range(20):  # commands again, every cycle: the fault clears (sets still queued from
        c.send(iwproto.MOTORS, left=3000, right=3000, enable=1)  # the silence come first)
        rs = c.read_until_status()
        if rs[-1].fields["faults"] & 1 == 0:
            cleared = bool(rs[-1].fields["flags"] & 1)
            break
    assert cleared
    c.close()
    time.sleep(0.3)  # a hang-up: the bridge zeroes the motors and waits for a new connection
    c2 = Client(link)
    c2.send(iwproto.HELLO, major=1, minor=0, board=0)
    assert any(m.type == iwproto.HELLO for m in c2.read_until_status())
    c2.close()
    b.send_signal(15)  # SIGTERM: motors off, a clean exit with the summary
    out, err = b.communicate(timeout=30)
    assert b.returncode == 0, err
    assert "watchdog" in err and "hung up" in err
    assert json.loads(out)["cycles"] > 30


def test_bridge_bad_world_gives_file_line_col(root, tmp_path):
    _, bridge, _ = tools()
    bad = tmp_path / "bad.xml"
    bad.write_text("<Scenario>\n</Scenario>")
    p = subprocess.run([bridge, "--mode", "virtual", "--world", str(bad), "--pty", str(tmp_path / "x"),
                        "--lockstep"], capture_output=True, text=True, timeout=30)
    assert p.returncode == 2 and p.stderr.strip() == f"{bad}:1:1: <Scenario> is missing the attribute Map"

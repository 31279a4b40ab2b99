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


def start_bridge(bridge, root, link, *extra):
    p = subprocess.Popen([bridge, "--mode", "virtual", "--world", str(root / SLALOM), "--pty", str(link),
                          "--lockstep", "--json", *extra], stdout=subprocess.PIPE,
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


def test_bridge_refuses_what_it_cannot_do_yet(root, tmp_path):
    _, bridge, _ = tools()
    for args in (["--mode", "augmented"], ["--mode", "virtual", "--world", str(root / SLALOM),
                                           "--pty", str(tmp_path / "x")]):
        p = subprocess.run([bridge, *args], capture_output=True, text=True, timeout=30)
        assert p.returncode == 2 and "iwbridge: only" in p.stderr


def test_bridge_bad_world_gives_file_line_col(root, tmp_path):
    _, bridge, _ = tools()
    bad = tmp_path / "bad.xml"
    bad.write_text("<Scenario>\n</Scenario>")
    p = subprocess.run([bridge, "--mode", "virtual", "--world", str(bad), "--pty", str(tmp_path / "x"),
                        "--lockstep"], capture_output=True, text=True, timeout=30)
    assert p.returncode == 2 and p.stderr.strip() == f"{bad}:1:1: <Scenario> is missing the attribute Map"

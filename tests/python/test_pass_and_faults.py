# SPDX-License-Identifier: MIT
"""Runs a CI job can trust: the scenario's <Pass> rule, iwsim run's exit codes and JUnit XML;
faults declared in a scenario or on the command line, each against the run without it; firmware
from a shared object (--firmware-lib)."""
import json
import os
import subprocess
import xml.etree.ElementTree as ET

SLALOM = "maps/scenarios/liacc_slalom.xml"


def scenario_with(root, tmp_path, extra, name="s.xml", robot_extra=""):
    """The slalom with `extra` elements added to the scenario (and `robot_extra` to its robot)."""
    text = (root / SLALOM).read_text().replace('Map="../IW_LIACC.xml"', f'Map="{root}/maps/IW_LIACC.xml"')
    text = text.replace("</Scenario>", extra + "\n</Scenario>")
    text = text.replace("</Robot>", robot_extra + "\n  </Robot>")
    p = tmp_path / name
    p.write_text(text)
    return p


def run_json(iwsim, path, *extra, check=0):
    return json.loads(iwsim("run", path, "--json", *extra, check=check).stdout)


def test_the_pass_rule_decides_the_exit_code(iwsim, root, tmp_path):
    ok = run_json(iwsim, root / SLALOM)  # defaults: all checkpoints, no collision, the time limit
    assert ok["passed"] is True and ok["robots"][0]["passed"] is True and ok["robots"][0]["reason"] == ""
    late = scenario_with(root, tmp_path, '<Pass Within="30"/>')
    out = run_json(iwsim, late, check=1)
    chair = out["robots"][0]
    assert out["passed"] is False and chair["reached_all"] is True and chair["passed"] is False
    assert "after Within=30 s" in chair["reason"]
    # A robot's own <Pass> overrides the scenario's.
    own = scenario_with(root, tmp_path, '<Pass Within="30"/>', "own.xml", '<Pass Within="100"/>')
    assert run_json(iwsim, own)["passed"] is True
    # Checkpoints not asked for: a chair stopped short passes while it touches nothing.
    lax = scenario_with(root, tmp_path, '<Pass ReachAll="No"/>', "lax.xml")
    assert run_json(iwsim, lax, "--cycles", "50")["passed"] is True
    assert run_json(iwsim, root / SLALOM, "--cycles", "50", check=1)["passed"] is False
    text = iwsim("run", root / SLALOM, "--cycles", "50", "--quiet", check=1).stdout
    assert "FAIL: reached 1 of 2 checkpoints" in text and text.splitlines()[-1] == "FAIL"


def test_bad_pass_and_fault_elements_are_refused_where_they_are(iwsim, root, tmp_path):
    for extra, says in (('<Pass MaxCollisions="-1"/>', "MaxCollisions must be >= 0"),
                        ('<Pass ReachAll="Maybe"/>', 'ReachAll="Maybe" is not Yes or No'),
                        ('<Pass Within="0"/>', "Within=0 is outside"),
                        ('<Fault Kind="melt" Robot="1"/>', 'kind "melt" is not'),
                        ('<Fault Kind="stuck" Robot="1" Value="5"/>', "needs a channel"),
                        ('<Fault Kind="stuck" Robot="1" Channel="9" Value="5"/>', "no sensor channel 9"),
                        ('<Fault Kind="dropout" Robot="7" Channel="0"/>', "no robot 7"),
                        ('<Fault Kind="weak-motor" Robot="1" Value="1.5"/>', "not a number in [0, 1]"),
                        ('<Fault Kind="frame-loss" Robot="1" Value="0.5" From="4" To="2"/>',
                         "to must be after its from")):
        p = scenario_with(root, tmp_path, extra, "bad.xml")
        r = iwsim("run", p, check=2)
        line = r.stderr.strip()
        assert line.startswith(f"{p}:") and says in line, (extra, line)
        file_line = int(line.split(":")[1])
        assert p.read_text().splitlines()[file_line - 1].strip().startswith(extra[:6])
    for spec, says in (("kind=stuck,robot=1", "needs a value"), ("kind=stuck,robot=1,colour=red", 'unknown key "colour"'),
                       ("kind=noise,robot=1,channel=0,value=x", 'value="x" is not a number'),
                       ("robot=1,robot=1", '"robot" given twice'), ("kind", "is not key=value")):
        r = iwsim("run", root / SLALOM, "--fault", spec, check=2)
        assert f"--fault {spec}" in r.stderr and says in r.stderr, (spec, r.stderr)


def test_junit_has_a_case_per_robot_and_checkpoint_and_escapes_names(iwsim, root, tmp_path):
    p = scenario_with(root, tmp_path, '<Pass Within="30"/>')
    p.write_text(p.read_text().replace('Name="WheelChair1"', 'Name="a&quot;b&lt;c&amp;"'))
    junit = tmp_path / "j.xml"
    iwsim("run", p, "--quiet", "--junit", junit, check=1)
    suite = ET.parse(junit).getroot().find("testsuite")
    cases = suite.findall("testcase")
    names = [c.get("name") for c in cases]
    assert names == ['robot 1 a"b<c&: pass rule', 'robot 1 a"b<c&: checkpoint 1', 'robot 1 a"b<c&: checkpoint 2']
    assert suite.get("tests") == "3" and suite.get("failures") == "2"
    assert "after Within=30 s" in cases[0].find("failure").get("message")
    assert cases[1].find("failure") is None  # reached at 0 s
    assert "after 30.000 s" in cases[2].find("failure").get("message")
    props = {q.get("name"): q.get("value") for q in suite.find("properties")}
    assert props["seed"] == "1" and len(props["hash"]) == 16
    # The same run writes the same file (simulated times, no clock).
    again = tmp_path / "k.xml"
    iwsim("run", p, "--quiet", "--junit", again, check=1)
    assert again.read_bytes() == junit.read_bytes()
    r = iwsim("run", root / SLALOM, "--quiet", "--junit", tmp_path / "no/such/dir/j.xml", check=3)
    assert "--junit" in r.stderr


def test_each_hal_fault_changes_the_run_as_it_says(iwsim, root, tmp_path):
    base = run_json(iwsim, root / SLALOM)
    chair = base["robots"][0]
    assert chair["collisions"] == 0 and chair["reached_all"]

    def with_fault(spec, check):
        return run_json(iwsim, root / SLALOM, "--fault", spec, check=check)
    # Both front sonars silent: the chair drives into box A.
    blind = run_json(iwsim, root / SLALOM, "--fault", "kind=dropout,robot=1,channel=0",
                     "--fault", "kind=dropout,robot=1,channel=1", check=1)["robots"][0]
    assert blind["collisions"] > 0 and not blind["reached_all"] and blind["final"]["x"] < 17.1
    # The front-left sonar stuck at 0.2 m from 5 s on: it stops short, touching nothing.
    stuck = with_fault("kind=stuck,robot=1,channel=0,value=200,from=5", 1)["robots"][0]
    assert stuck["collisions"] == 0 and not stuck["reached_all"] and stuck["final"]["x"] < 17.0 - 0.84
    # ... only from 5 s to 20 s (while it nears box A): it goes on afterwards and arrives, touching
    # nothing, on a course of its own (a phantom over floor the other sonars see empty is not
    # believed, so it need not arrive later).
    blip = with_fault("kind=stuck,robot=1,channel=0,value=200,from=5,to=20", 0)["robots"][0]
    assert blip["reached_all"] and blip["collisions"] == 0
    assert blip["checkpoints"][1] != chair["checkpoints"][1] and blip["final"] != chair["final"]
    # 300 mm of noise on a front sonar: it misjudges the boxes and touches.
    noisy = with_fault("kind=noise,robot=1,channel=0,value=300", 1)
    assert noisy["hash"] != base["hash"] and noisy["robots"][0]["collisions"] > 0
    # A slipping encoder under-reads the distance: the chair's odometry lags, its course differs
    # (and its local map, drawn with that odometry, is wrong enough that it touches a box).
    slip = with_fault("kind=encoder-slip,robot=1,value=0.2", 1)["robots"][0]
    assert slip["checkpoints"][1] != chair["checkpoints"][1] and slip["final"] != chair["final"]
    # A weak left motor pulls it left into box A's side of the corridor.
    weak = with_fault("kind=weak-motor,robot=1,wheel=left,value=0.7", 1)["robots"][0]
    assert weak["collisions"] > 0 and not weak["reached_all"]


def test_a_declared_fault_is_the_command_lines(iwsim, root, tmp_path):
    declared = scenario_with(root, tmp_path, '<Fault Kind="stuck" Robot="1" Channel="0" Value="200" From="5" To="20"/>')
    a = run_json(iwsim, declared)
    b = run_json(iwsim, root / SLALOM, "--fault", "kind=stuck,robot=1,channel=0,value=200,from=5,to=20")
    assert a["hash"] == b["hash"] and a["hash"] != run_json(iwsim, root / SLALOM)["hash"]


def test_firmware_from_a_shared_object(iwsim, root, tmp_path):
    """--firmware-lib: a robot's Firmware="NAME" is a registered name or a symbol of a loaded
    library; a name found nowhere is refused at its attribute."""
    src = tmp_path / "fw.c"
    src.write_text('#include "iwhal/hal.h"\n'
                   'void creep(void) { for (;;) { iwh_motors(0.3f, 0.3f); iwh_wait_cycle(); } }\n')
    lib = tmp_path / "libcreep.so"
    subprocess.run(["cc", "-std=c99", "-Wall", "-Werror", "-pedantic", "-fPIC", "-shared",
                    f"-I{root}/firmware_shim/include", str(src), "-o", str(lib)], check=True)
    p = scenario_with(root, tmp_path, "", "creep.xml")
    p.write_text(p.read_text().replace('Firmware="avoid"', 'Firmware="creep"'))
    out = run_json(iwsim, p, "--firmware-lib", lib, "--cycles", "30", check=1)
    chair = out["robots"][0]
    assert chair["firmware"] == "creep" and chair["final"]["x"] > 10.2 and abs(chair["final"]["y"] - 6.1) < 1e-9
    missing = iwsim("run", p, check=2).stderr.strip()
    line = next(i for i, t in enumerate(p.read_text().splitlines(), 1) if 'Firmware="creep"' in t)
    assert missing.startswith(f"{p}:{line}:") and 'no firmware named "creep"' in missing
    assert "registered: joystick, avoid, door" in missing
    bad = iwsim("run", p, "--firmware-lib", tmp_path / "nope.so", check=2).stderr
    assert "--firmware-lib" in bad and "nope.so" in bad


def test_iwsim_run_has_the_command_line_habits(iwsim, root):
    h = iwsim("run", "--help", check=0)
    assert h.stdout.startswith("usage: iwsim run") and "exit: 0" in h.stdout and h.stderr == ""
    assert iwsim("run", "--version", check=0).stdout.startswith("iwsim ")
    for args, says in ((["--cycles", "1x"], "--cycles 1x"), (["--cycles", "abc"], "--cycles abc"),
                       (["--seed", "-1"], "--seed -1"), (["--seed", "1e3"], "--seed 1e3"),
                       (["--bogus"], "unknown option '--bogus'"), (["--log"], "--log needs a value")):
        r = iwsim("run", root / SLALOM, *args, check=2)
        assert says in r.stderr, (args, r.stderr)
    assert "needs a SCENARIO" in iwsim("run", check=2).stderr
    for cmd in (["trace", "--help"], ["bench", "--help"], ["map", "info", "--help"], ["params", "--help"]):
        r = iwsim(*cmd, check=0)
        assert r.stdout.startswith("usage: iwsim"), cmd


def test_link_faults_in_the_bridge(root, tmp_path):
    """frame-loss and frame-corrupt cost the firmware report sets, which it goes on without;
    board-silent makes the serial firmware stop the chair and exit 3."""
    iwsim, bridge, serial = os.environ["IWSIM"], os.environ["IWBRIDGE"], os.environ["IWFW_SERIAL"]
    import iwsimd_harness
    params = subprocess.run([iwsim, "params", str(root / SLALOM), "1"], capture_output=True, text=True,
                            check=True).stdout.strip()

    def drive(fault, cycles=60):
        link = tmp_path / f"boards{abs(hash(str(fault)))}"
        faults = [] if not fault else [fault] if isinstance(fault, str) else fault
        b = iwsimd_harness.spawn([bridge, "--mode", "virtual", "--world", root / SLALOM, "--pty", link,
                                  "--lockstep", "--json", *[a for f in faults for a in ("--fault", f)]])
        for _ in range(100):
            if link.exists():
                break
            import time
            time.sleep(0.05)
        fw = subprocess.run([serial, "--tty", str(link), "--firmware", "avoid", "--params", params,
                             "--cycles", str(cycles)], capture_output=True, text=True, timeout=120)
        out, err = b.communicate(timeout=30)
        return fw, json.loads(out)
    fw, clean = drive(None)
    assert fw.returncode == 0 and clean["fault_frames_lost"] == 0 and clean["fault_frames_corrupted"] == 0
    fw, lossy = drive("kind=frame-loss,robot=1,value=0.05,from=1,to=3")
    assert fw.returncode == 0 and lossy["fault_frames_lost"] > 0
    fw, corrupt = drive("kind=frame-corrupt,robot=1,value=0.05,from=1,to=3")
    assert fw.returncode == 0 and corrupt["fault_frames_corrupted"] > 0
    assert corrupt["hash"] != clean["hash"] or corrupt["fault_frames_corrupted"] > 0
    # The sensor and wheel faults apply to the bridge's chair as to in-process firmware: the same
    # run, bit for bit, over the pty.
    hal = ["kind=noise,robot=1,channel=1,value=80", "kind=stuck,robot=1,channel=0,value=900,from=4,to=7",
           "kind=encoder-slip,robot=1,wheel=right,value=0.1", "kind=weak-motor,robot=1,wheel=left,value=0.9"]
    fw, faulty = drive(hal, cycles=200)
    assert fw.returncode == 0, fw.stderr
    inproc = json.loads(subprocess.run([iwsim, "run", str(root / SLALOM), "--cycles", "200", "--json",
                                        *[a for f in hal for a in ("--fault", f)]],
                                       capture_output=True, text=True).stdout)
    plain = json.loads(subprocess.run([iwsim, "run", str(root / SLALOM), "--cycles", "200", "--json"],
                                      capture_output=True, text=True).stdout)
    # (Poses, not hashes: the chair is still moving at the end, and the bridge, as it must, zeroes
    # its command when the firmware hangs up.)
    final = inproc["robots"][0]["final"]
    assert (faulty["x"], faulty["y"]) == (final["x"], final["y"])
    assert final != plain["robots"][0]["final"]
    fw, silent = drive("kind=board-silent,robot=1,from=2")
    assert fw.returncode == 3 and "stopped answering" in fw.stderr
    assert silent["fault_frames_silenced"] > 0 and silent["cycles"] < 60

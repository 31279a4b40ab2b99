# SPDX-License-Identifier: MIT
"""The iwsim command line, driven as a user would: exit codes, messages and JSON output."""
import json

CORPUS = "tests/data/ciberrato-labs"


def test_map_check_accepts_the_seed_maps_and_the_corpus(iwsim, root):
    maps = sorted((root / "maps").glob("*.xml"))  # the seed's two and the door hall
    files = sorted((root / CORPUS).rglob("*.xml")) + maps
    assert len(files) == 141 + len(maps) and len(maps) >= 3
    p = iwsim("map", "check", *files, check=0)
    lines = p.stdout.splitlines()
    assert len(lines) == len(files)
    kinds = [line.rsplit("(", 1)[1].rstrip(")") for line in lines]
    assert kinds.count("lab") == 69 + len(maps) and kinds.count("grid") == 62
    assert kinds.count("parameters") == 10


def test_map_check_reports_each_broken_file_and_exits_1(iwsim, root):
    good = root / "maps/IW_LIACC.xml"
    bad = root / "tests/data/broken/missing_y.xml"
    p = iwsim("map", "check", good, bad, check=1)
    assert f"{good}: ok (lab)" in p.stdout
    assert p.stderr.strip() == f"{bad}:4:5: <Corner> is missing the attribute Y"


def test_map_info_json_of_a_lab(iwsim, root):
    p = iwsim("map", "info", root / "maps/ThesisExampleMap.xml", "--json", check=0)
    info = json.loads(p.stdout)
    assert info["kind"] == "lab" and info["name"] == "ThesisExampleMap"
    assert (info["width"], info["height"]) == (28, 14)
    assert len(info["walls"]) == 2 and len(info["walls"][1]["corners"]) == 6
    assert info["beacons"] == [{"x": 25, "y": 7, "height": 30}]
    assert info["targets"] == [{"x": 25, "y": 7, "radius": 1.5}]


def test_map_info_json_of_a_grid_and_parameters(iwsim, root):
    grid = json.loads(iwsim("map", "info", root / CORPUS / "rmi-2122/C1-grid.xml", "--json",
                            check=0).stdout)
    assert grid["kind"] == "grid" and grid["positions"][0] == {"x": 3, "y": 11, "dir": 0}
    params = json.loads(iwsim("map", "info", root / CORPUS / "rmi-2122/C1-config.xml", "--json",
                              check=0).stdout)
    assert params["kind"] == "parameters" and params["sim_time"] == 5000


def trace(iwsim, root, *extra, actions="0.15 0.15 20\n"):
    p = iwsim("trace", "--map", root / "maps/ThesisExampleMap.xml", "--robot",
              root / "tests/data/robots/prototype.xml", "--actions", "-", *extra, stdin=actions,
              check=0)
    return [json.loads(line) for line in p.stdout.splitlines()]


def test_trace_prints_a_step_object_per_step_then_the_hash(iwsim, root):
    out = trace(iwsim, root, "--pose", "3,4,0", "--no-noise")
    assert len(out) == 21
    assert [o["step"] for o in out[:-1]] == list(range(1, 21))
    assert out[-1]["final"] is True and len(out[-1]["hash"]) == 16
    last = out[-2]
    assert abs(last["t"] - 2.0) < 1e-12
    assert last["motors"][0] == last["motors"][1] and 0.14 < last["motors"][0] <= 0.15
    assert last["x"] > 3.5 and last["y"] == 4 and last["dir"] == 0
    assert [s["id"] for s in last["sensors"]] == list(range(8))
    front = last["sensors"][0]
    # Nothing within the SRF08's 6 m ahead of (3.x, 4): the first wall is at x = 11.5.
    assert front["status"] == "no-return" and front["distance"] is None and front["value"] == 0
    right = last["sensors"][3]  # facing -y: the lab's bottom, 4 - 0.24 m away
    assert right["status"] == "ok" and abs(right["distance"] - 3.76) < 1e-9
    assert right["value"] == 3.76  # 1 cm steps, no noise
    assert last["sensors"][2]["status"] == "no-return"  # the top is 9.76 m away


def test_trace_is_deterministic_per_seed(iwsim, root):
    a = trace(iwsim, root, "--pose", "3,7,0", "--seed", "4")[-1]["hash"]
    b = trace(iwsim, root, "--pose", "3,7,0", "--seed", "4")[-1]["hash"]
    c = trace(iwsim, root, "--pose", "3,7,0", "--seed", "5")[-1]["hash"]
    assert a == b != c


def test_trace_drives_a_real_robot_by_pose_lines(iwsim, root, tmp_path):
    robot = tmp_path / "real.xml"
    robot.write_text('<Robot Name="R" Type="Real" Width="1" Height="0.6" COM="0.5"/>')
    p = iwsim("trace", "--map", root / "maps/ThesisExampleMap.xml", "--robot", robot, "--pose",
              "2,2,0", "--actions", "-", stdin="pose 5 6 90\npose 12 7 0\n", check=0)
    out = [json.loads(line) for line in p.stdout.splitlines()]
    assert (out[0]["x"], out[0]["y"], out[0]["dir"]) == (5, 6, 90)
    assert out[0]["collision"] is False
    assert (out[1]["x"], out[1]["y"]) == (12, 7) and out[1]["collision"] is True  # in a wall


def test_trace_bad_action_line_names_the_line(iwsim, root):
    p = iwsim("trace", "--map", root / "maps/ThesisExampleMap.xml", "--robot",
              root / "tests/data/robots/prototype.xml", "--pose", "3,7,0", "--actions", "-",
              stdin="0.1 0.1 3\nforward please\n", check=2)
    assert p.stderr.strip().startswith("<stdin>:2: expected")
    assert len(p.stdout.splitlines()) == 3  # the steps before the bad line were printed


def test_trace_bad_robot_file_gives_file_line_col(iwsim, root, tmp_path):
    robot = tmp_path / "bad.xml"
    robot.write_text('<Robot Name="R"\n  COM="1.2"/>')
    p = iwsim("trace", "--map", root / "maps/ThesisExampleMap.xml", "--robot", robot, "--pose",
              "2,2,0", "--actions", "-", stdin="", check=2)
    assert p.stderr.strip() == f"{robot}:2:3: COM=1.2 is outside ]0, 1["


def test_bench_json_reports_every_case(iwsim):
    p = iwsim("bench", "--json", "--steps", "50", check=0)
    out = json.loads(p.stdout)
    assert [c["case"] for c in out["cases"]] == ["liacc-1", "crowd-100", "crowd-1000", "slalom-fw"]
    for c in out["cases"]:
        assert c["steps"] == 50 and c["steps_per_second"] > 0 and len(c["hash"]) == 16
        if c["case"] != "slalom-fw":
            assert c["best_chunk_steps_per_second"] >= c["median_chunk_steps_per_second"] > 0
    assert [c["robots"] for c in out["cases"]] == [1, 100, 1000, 1]
    # The large cases run when named; the build time is reported (a figure, not a limit).
    big = json.loads(iwsim("bench", "--json", "--steps", "2", "--case", "crowd-10k", check=0).stdout)
    (c,) = big["cases"]
    assert c["robots"] == 10000 and c["steps"] == 2 and c["build_seconds"] > 0 and len(c["hash"]) == 16


SLALOM = "maps/scenarios/liacc_slalom.xml"


def test_run_slalom_reports_checkpoints_collisions_and_hash(iwsim, root):
    out = json.loads(iwsim("run", root / SLALOM, "--json", check=0).stdout)
    assert out["scenario"] == "liacc_slalom" and out["seed"] == 1 and out["noise"] is True
    (chair,) = out["robots"]
    assert chair["firmware"] == "avoid" and chair["reached_all"] is True
    assert chair["checkpoints"][0] == 0 and 30 < chair["checkpoints"][1] < 120
    # At least the 9.5 m to the last checkpoint's circle; a slalom with a back-off is longer.
    assert chair["collisions"] == 0 and 9.5 < chair["path_length"] < 13
    assert abs(chair["final"]["x"] - 20) < 0.5 and abs(chair["final"]["y"] - 6.1) < 0.5
    text = iwsim("run", root / SLALOM, "--quiet", check=0).stdout
    assert "checkpoints 1@0.0s 2@" in text and "collisions 0" in text
    assert text.splitlines()[-2:] == ["hash " + out["hash"], "PASS"]


def test_run_is_deterministic_per_seed(iwsim, root):
    def run(*extra):
        return json.loads(iwsim("run", root / SLALOM, "--json", *extra, check=0).stdout)
    assert run("--seed", "7")["hash"] == run("--seed", "7")["hash"]
    assert run("--seed", "7")["hash"] != run("--seed", "8")["hash"]
    # Without noise the seed changes nothing that moves (the hash still covers the generators'
    # states): the same checkpoints, path and final pose.
    assert run("--seed", "7", "--no-noise")["robots"] == run("--seed", "8", "--no-noise")["robots"]


def test_run_bad_scenario_exits_2_with_file_line_col(iwsim, root, tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text('<Scenario Map="%s">\n  <Checkpoint X="1"/>\n</Scenario>' % (root / "maps/IW_LIACC.xml"))
    p = iwsim("run", bad, check=2)
    assert p.stderr.strip() == f"{bad}:2:3: <Checkpoint> is missing the attribute Y"


def fit(root, log):
    import subprocess
    import sys
    p = subprocess.run([sys.executable, str(root / "tools/fit_dynamics.py"), str(log)],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    words = p.stdout.split()
    return float(words[1]), float(words[4]), float(words[8])


def test_7_2_fit_recovers_max_speed_and_curve_from_both_logs(iwsim, root, tmp_path):
    csv_log, annex = tmp_path / "d.csv", tmp_path / "d.txt"
    iwsim("run", root / "maps/scenarios/dynamic_7_2.xml", "--quiet", "--log", csv_log,
          "--annex-c", annex, check=0)
    analytic = 0.1 * __import__("math").log(0.1 / 0.9) / __import__("math").log(0.83)
    for log in (csv_log, annex):
        vmax, curve, rise = fit(root, log)
        assert abs(vmax - 0.49) / 0.49 < 0.01, log
        assert abs(curve - 0.83) / 0.83 < 0.01, log
        assert abs(rise - analytic) < 0.05, log


def test_logs_have_the_documented_columns(iwsim, root, tmp_path):
    csv_log, annex = tmp_path / "s.csv", tmp_path / "s.txt"
    out = json.loads(iwsim("run", root / SLALOM, "--json", "--log", csv_log, "--annex-c", annex,
                           check=0).stdout)
    rows = csv_log.read_text().splitlines()
    assert rows[0].startswith("t,robot,x,y,dir_deg,v,motor_left,motor_right,enc_left,enc_right,"
                              "collision,collisions,s0_value,s0_distance")
    assert len(rows) == 1 + out["cycles"] + 1  # header, the start, one row per cycle
    last = rows[-1].split(",")
    assert abs(float(last[2]) - out["robots"][0]["final"]["x"]) < 1e-9
    lines = annex.read_text().splitlines()
    assert lines[0] == "V=[" and lines[-1] == "]" and len(lines) == out["cycles"] + 3
    cols = lines[-2].split(",")
    assert len(cols) == 10 and all("/" in c for c in cols[3:7])
    assert abs(float(cols[8]) - out["robots"][0]["final"]["x"]) < 0.006


def test_plot_writes_a_png(iwsim, root, tmp_path):
    import subprocess
    import sys
    log, png = tmp_path / "s.csv", tmp_path / "s.png"
    iwsim("run", root / SLALOM, "--quiet", "--log", log, check=0)
    p = subprocess.run([sys.executable, str(root / "tools/plot.py"), str(root / SLALOM), str(log),
                        str(png)], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20000


def test_fit_dynamics_refuses_a_log_without_a_step_input(root, tmp_path):
    import subprocess
    import sys
    header = "t,robot,x,y\n"
    still = tmp_path / "still.csv"
    still.write_text(header + "".join("%g,1,5,5\n" % (0.1 * k) for k in range(20)))
    cruise = tmp_path / "cruise.csv"  # already at speed from the first sample
    cruise.write_text(header + "".join("%g,1,%g,5\n" % (0.1 * k, 5 + 0.05 * k) for k in range(20)))
    for log, why in ((still, "never moves"), (cruise, "does not start from rest")):
        p = subprocess.run([sys.executable, str(root / "tools/fit_dynamics.py"), str(log)],
                           capture_output=True, text=True, timeout=60)
        assert p.returncode == 1 and why in p.stderr and p.stdout == "", (log, p.stdout, p.stderr)


def test_python_tools_run_with_the_project_venv_whatever_python_starts_them(iwsim, root, tmp_path):
    """A bare interpreter without the project's packages (a venv of its own, so it surely lacks
    matplotlib) runs tools/plot.py: the tool starts itself again with the project's venv."""
    import subprocess
    import sys
    bare = tmp_path / "bare"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(bare)], check=True, timeout=120)
    python = str(bare / "bin/python")
    assert subprocess.run([python, "-c", "import matplotlib"], capture_output=True).returncode != 0
    log, png = tmp_path / "s.csv", tmp_path / "s.png"
    iwsim("run", root / SLALOM, "--quiet", "--cycles", "50", "--log", log, check=1)  # cut short: fails
    p = subprocess.run([python, str(root / "tools/plot.py"), str(root / SLALOM), str(log), str(png)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_iwfw_serial_has_the_command_line_habits():
    """--help on stdout with exit 0, --version, and every bad option or value refused with exit 2
    and a message naming it (numbers read strictly: "1x" is not 1)."""
    import os
    import subprocess
    serial = os.environ["IWFW_SERIAL"]

    def run(*args):
        return subprocess.run([serial, *args], capture_output=True, text=True, timeout=30)
    h = run("--help")
    assert h.returncode == 0 and h.stdout.startswith("usage: iwfw-serial") and h.stderr == ""
    v = run("--version")
    assert v.returncode == 0 and v.stdout.startswith("iwfw-serial ")
    for args, says in ((["--tty", "x", "--firmware", "avoid", "--cycles", "1x"], "--cycles 1x"),
                       (["--tty", "x", "--firmware", "avoid", "--cycles", "abc"], "--cycles abc"),
                       (["--tty", "x", "--firmware", "avoid", "--cycle-ms", "70000"], "--cycle-ms 70000"),
                       (["--tty", "x", "--firmware", "nope"], "--firmware nope"),
                       (["--bogus"], "--bogus"),
                       (["--tty"], "--tty needs a value"),
                       (["--tty", "x"], "--firmware is needed (registered: joystick, avoid, door)"),
                       (["--firmware", "avoid"], "--tty is needed"),
                       (["--tty", "x", "--firmware", "avoid", "--baud", "12345"], "baud 12345"),
                       (["--tty", "x", "--firmware", "avoid", "--params", "speed=fast"],
                        '"speed=fast" is not name=number'),
                       (["--firmware-lib", "/nonexistent/libfw.so"], "--firmware-lib /nonexistent/libfw.so")):
        p = run(*args)
        assert p.returncode == 2 and says in p.stderr, (args, p.stderr)


def test_every_program_has_the_command_line_habits(root, tmp_path):
    """iwsimd, iwbridge, the Python tools and the shell tools: --help on stdout with exit 0,
    --version, and a bad option or value refused with exit 2 naming it (strict numbers)."""
    import os
    import subprocess

    def run(*args):
        return subprocess.run([str(a) for a in args], capture_output=True, text=True, timeout=60)
    lab = root / "maps/IW_LIACC.xml"
    bin_dir = os.path.dirname(os.environ["IWSIM"])
    benches = [os.path.join(bin_dir, b) for b in ("iwsimd-floor", "iwbridge-bench")]
    for exe in (os.environ["IWSIMD"], os.environ["IWBRIDGE"], *benches):
        name = os.path.basename(exe)
        h = run(exe, "--help")
        assert h.returncode == 0 and h.stdout.startswith(f"usage: {name}") and h.stderr == "", name
        v = run(exe, "--version")
        assert v.returncode == 0 and v.stdout.startswith(f"{name} 0."), name
    for args, says in ((["--lab", lab, "--port", "70000"], "--port 70000"),
                       (["--lab", lab, "--cycles", "1x"], "--cycles 1x"),
                       (["--lab", lab, "--cycle-ms", "abc"], "--cycle-ms abc"),
                       (["--lab", lab, "--speed", "fast"], "--speed fast"),
                       (["--lab", lab, "--bogus"], "unknown option '--bogus'"),
                       (["--lab"], "--lab needs a value"),
                       ([], "give one of --lab and --scenario")):
        p = run(os.environ["IWSIMD"], *args)
        assert p.returncode == 2 and says in p.stderr, (args, p.stderr)
    assert "--port 70000" in run(benches[0], "--port", "70000").stderr
    assert "--trips 1x" in run(benches[1], "a", "b", "--trips", "1x").stderr
    slalom = root / "maps/scenarios/liacc_slalom.xml"
    for args, says in ((["--mode", "virtual", "--world", slalom, "--pty", tmp_path / "x", "--robot", "1x"],
                        "--robot 1x"),
                       (["--mode", "virtual", "--world", slalom, "--pty", tmp_path / "x", "--watchdog-ms", "-5"],
                        "--watchdog-ms -5"),
                       (["--mode", "warp", "--world", slalom, "--pty", tmp_path / "x"], "--mode warp"),
                       (["--mode", "virtual", "--world", slalom, "--pty", tmp_path / "x", "--fault", "kind=x"],
                        'kind "x" is not'),
                       (["--mode", "virtual", "--world", slalom], "--pty is needed")):
        p = run(os.environ["IWBRIDGE"], *args)
        assert p.returncode == 2 and says in p.stderr, (args, p.stderr)
    python = root / ".venv/bin/python"
    for tool in ("plot.py", "fit_dynamics.py", "gen_world.py", "iwsimd_bench.py", "iwcan_bench.py",
                 "soak.py", "simple_agent.py", "door_agent.py", "wheelchair_agent.py"):
        v = run(python, root / "tools" / tool, "--version")
        assert v.returncode == 0 and v.stdout.strip() == f"{tool} 0.1.0", (tool, v.stdout, v.stderr)
        assert run(python, root / "tools" / tool, "--bogus").returncode == 2, tool
    assert run(root / "tools/iwcan", "--version").stdout.strip() == "iwcan 0.1.0"
    assert run(root / "tools/campaign", "--version").stdout.strip() == "campaign 0.1.0"
    assert run(root / "tools/campaign", "x.toml", "--out", tmp_path / "o", "--limit", "0").returncode == 2
    for script in ("demo", "test", "setup", "sanitize"):
        h = run(root / "tools" / script, "--help")
        assert h.returncode == 0 and h.stdout.startswith(f"tools/{script}:"), (script, h.stdout)
        assert run(root / "tools" / script, "--version").stdout.strip() == f"{script} 0.1.0"
        bad = run(root / "tools" / script, "--bogus")
        assert bad.returncode == 2 and "--bogus" in bad.stderr, script

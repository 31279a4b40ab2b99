# SPDX-License-Identifier: MIT
"""tools/viewer in a real headless Chromium against a live iwsimd: what the page draws is read
back as pixels at screen positions computed from the map and the poses; the 3D cameras follow
the chair; a body placed from the page is seen by a robot's sonar; the keyboard drives a chair;
a replay shows the logged pose at the scrubbed time; hostile input is refused with a message."""
import json
import math
import os
import threading
import time
import urllib.error
import urllib.request

import pytest

import iwsimd_harness
import viewer_harness as vh
from viewer_harness import Page

iwclient = iwsimd_harness.iwclient
SLALOM = "maps/scenarios/liacc_slalom.xml"
LIACC = "maps/IW_LIACC.xml"


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=vh.CHROMIUM, args=vh.CHROMIUM_ARGS)
        yield b
        b.close()


def get_json(url):
    with urllib.request.urlopen(url, timeout=10) as r:
        return json.loads(r.read())


def hexcolor(rgba):
    return "#%02x%02x%02x" % tuple(rgba[:3])


def inside(pt, poly):
    x, y = pt
    c = False
    for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1]):
        if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
            c = not c
    return c


def wall_interior(walls):
    """A point well inside the largest wall (by its bounding box), found on a fine lattice."""
    def area(w):
        xs, ys = [p[0] for p in w["corners"]], [p[1] for p in w["corners"]]
        return (max(xs) - min(xs)) * (max(ys) - min(ys))
    w = max(walls, key=area)["corners"]
    xs, ys = [p[0] for p in w], [p[1] for p in w]
    best = None
    for i in range(1, 40):
        for j in range(1, 40):
            p = (min(xs) + (max(xs) - min(xs)) * i / 40, min(ys) + (max(ys) - min(ys)) * j / 40)
            if inside(p, w):
                d = min(min(abs(p[0] - a) for a in xs), min(abs(p[1] - b) for b in ys))
                if best is None or d > best[0]:
                    best = (d, p)
    return best[1]


def body_point(r, u, v):
    """A point in a robot's frame (u forward, v left, from the centre of movement) in the world."""
    a = math.radians(r["dir"])
    return r["x"] + math.cos(a) * u - math.sin(a) * v, r["y"] + math.sin(a) * u + math.cos(a) * v


class DrivingAgent:
    """A chair registered over UDP, answering every Measures with the powers it is set to, and
    keeping the newest Measures' sonar values."""

    def __init__(self, server, x, y, dir_deg, name="agent"):
        from viewer_lib import driver
        self.agent = iwclient.Agent.robot(server, driver.prototype_registration(name, x, y, dir_deg))
        self.powers = (0.0, 0.0)
        self.values = {}
        self.count = 0
        self.done = False
        self.thread = threading.Thread(target=self.loop, daemon=True)
        self.thread.start()

    def loop(self):
        while not self.done:
            try:
                m = self.agent.latest_measures()
            except OSError:
                return
            self.values = iwclient.ir_values(m)
            self.count += 1
            self.agent.actions(*self.powers)

    def next_values(self, timeout=5.0):
        """The sonar values of a Measures made after this call."""
        n, t0 = self.count, time.monotonic()
        while self.count < n + 2:
            assert time.monotonic() - t0 < timeout, "no Measures"
            time.sleep(0.01)
        return dict(self.values)

    def close(self):
        self.done = True
        self.agent.close()


@pytest.fixture
def standing_slalom(root):
    """The slalom's world, not started: the chair stands at its start pose (10, 6.1, 0)."""
    _, server = vh.iwsimd("--scenario", root / SLALOM, "--realtime")
    _, url = vh.viewer("--server", "%s:%d" % server, "--scenario", str(root / SLALOM))
    return server, url


def test_2d_draws_the_walls_and_the_chair_where_they_are(browser, standing_slalom, root):
    server, url = standing_slalom
    page = Page(browser, url + "?view=2d")
    page.wait("iwsimViewer.world.robots.size === 1 && iwsimViewer.world.lab !== null")
    colors = page.js("iwsimViewer.COLORS")
    lab = page.js("iwsimViewer.world.lab")
    r = page.js("iwsimViewer.world.robots.get(1)")
    assert (r["x"], r["y"], r["dir"], r["width"], r["height"], r["com"]) == (10, 6.1, 0, 1.04, 0.66, 0.81)
    # a wall's inside is wall-coloured
    wx, wy = wall_interior(lab["walls"])
    assert hexcolor(page.js("([x, y]) => iwsimViewer.pixel2d(x, y)", [wx, wy])) == colors["wall"]
    # open floor far from everything is the floor's colour (between grid lines)
    assert hexcolor(page.js("([x, y]) => iwsimViewer.pixel2d(x, y)", [30.5, 2.5])) == colors["floor"]
    # the chair's body (off its heading line) is its type's colour, inside the true rectangle:
    # the centre of movement is 0.81 of the width behind the front (zoomed to 100 px/m: 0.1 m is
    # 10 px from the outline)
    page.js("iwsimViewer.zoomTo(10.3, 6.1, 100)")
    front, rear = r["com"] * r["width"], -(1 - r["com"]) * r["width"]
    for u in (front - 0.1, rear + 0.1, 0.3):
        for v in (r["height"] / 2 - 0.1, -r["height"] / 2 + 0.1):
            p = body_point(r, u, v)
            assert hexcolor(page.js("([x, y]) => iwsimViewer.pixel2d(x, y)", list(p))) == colors["body"]["Simulated"], (u, v)
    # and not beyond it
    for u, v in ((front + 0.1, 0.2), (rear - 0.1, 0.2), (0.3, r["height"] / 2 + 0.1)):
        p = body_point(r, u, v)
        assert hexcolor(page.js("([x, y]) => iwsimViewer.pixel2d(x, y)", list(p))) != colors["body"]["Simulated"], (u, v)
    # the checkpoints of the scenario are listed; the memo box shows the chair
    assert page.js("iwsimViewer.world.checkpoints.length") == 2
    memo = page.page.inner_text("#memo")
    assert "WheelChair1 (Id 1)" in memo and "COM 0.81" in memo and "sensor 7" in memo
    page.shot("2d.png")
    page.close()


def test_status_answers_json_with_the_robots_and_their_poses(standing_slalom):
    server, url = standing_slalom
    deadline = time.monotonic() + 10
    while True:
        s = get_json(url + "status")
        if s["robots"] or time.monotonic() > deadline:
            break
        time.sleep(0.1)
    assert s["connected"] is True and s["mode"] == "live" and s["server"] == "%s:%d" % server
    assert s["robots"][0]["id"] == 1 and s["robots"][0]["x"] == 10 and s["robots"][0]["y"] == 6.1
    assert s["time"] == 0 and s["sim_time_s"] == 0  # not started


def test_the_detailed_viewer_status_carries_motors_and_sensors_and_the_plain_one_does_not(root):
    _, server = vh.iwsimd("--scenario", root / SLALOM, "--realtime", "--autostart", "--no-noise")
    detailed = iwclient.Agent(server, '<View Detail="Sensors"/>')
    plain = iwclient.Agent.viewer(server)
    assert detailed.parameters.get("CycleTime") == "100"  # the scenario's dt, not the default 50
    d = detailed.receive_root("Robot")
    p = plain.receive_root("Robot")
    assert [e.tag for e in p] == ["Position"]
    assert [e.tag for e in d][:3] == ["Position", "Motion", "Motors"]
    sensors = d.findall("IRSensor")
    assert len(sensors) == 8 and sensors[2].get("Angle") == "90" and sensors[2].get("X") == "0.54"
    assert float(sensors[0].get("Distance")) > 0 and d.find("Motion").get("Shape") == "Rectangle"


def corridor_with_agent(root, name):
    """The LIACC lab at real time without noise, an agent's chair at (12, 6.1, 0) and a viewer."""
    _, server = vh.iwsimd("--lab", root / LIACC, "--realtime", "--autostart", "--no-noise")
    agent = DrivingAgent(server, 12.0, 6.1, 0.0, name=name)
    _, url = vh.viewer("--server", "%s:%d" % server)
    return agent, url


def test_an_agents_chair_moves_on_screen_and_the_cameras_follow_it(browser, root):
    agent, url = corridor_with_agent(root, "mover")
    page = Page(browser, url + "?view=3d&camera=first&robot=1")
    page.wait("iwsimViewer.world.robots.size === 1 && iwsimViewer.camera3d() !== null")
    page.wait("iwsimViewer.camera3d().target === 1")
    before = page.js("[iwsimViewer.world.robots.get(1), iwsimViewer.camera3d()]")
    agent.powers = (0.1, 0.1)
    page.wait("iwsimViewer.world.robots.get(1).x > 13.0")
    agent.powers = (-0.05, 0.05)  # turn left on the spot
    page.wait("iwsimViewer.world.robots.get(1).dir > 30")
    agent.powers = (0.0, 0.0)
    time.sleep(0.5)
    page.page.wait_for_timeout(200)
    after = page.js("[iwsimViewer.world.robots.get(1), iwsimViewer.camera3d()]")
    for r, cam in (before, after):
        # first person: at the seated eye, on the chair, looking along its heading
        ex, ey = body_point(r, 0.25, 0.0)
        assert abs(cam["x"] - ex) < 0.05 and abs(cam["y"] - ey) < 0.05 and cam["z"] == pytest.approx(1.2)
        assert abs((cam["heading"] - r["dir"] + 180) % 360 - 180) < 2.0
    assert after[1]["x"] > before[1]["x"] + 0.9 and after[1]["heading"] > before[1]["heading"] + 25
    page.shot("3d_first_person.png")
    page.page.select_option("#camera", "third")
    page.page.wait_for_timeout(300)
    cam = page.js("iwsimViewer.camera3d()")
    r = page.js("iwsimViewer.world.robots.get(1)")
    bx, by = body_point(r, -3.0, 0.0)
    assert cam["mode"] == "third" and abs(cam["x"] - bx) < 0.05 and abs(cam["y"] - by) < 0.05 and cam["z"] == 2.0
    page.shot("3d_third_person.png")
    page.page.select_option("#camera", "free")
    page.page.wait_for_timeout(300)
    assert page.js("iwsimViewer.camera3d().mode") == "free"
    page.shot("3d_free.png")
    # and in 2D the body is drawn where the chair now is
    page.js("iwsimViewer.setView('2d')")
    r = page.js("iwsimViewer.world.robots.get(1)")
    colors = page.js("iwsimViewer.COLORS")
    page.js("([x, y]) => iwsimViewer.zoomTo(x, y, 100)", [r["x"], r["y"]])
    p = body_point(r, 0.3, 0.2)
    assert hexcolor(page.js("([x, y]) => iwsimViewer.pixel2d(x, y)", list(p))) == colors["body"]["Simulated"]
    assert hexcolor(page.js("([x, y]) => iwsimViewer.pixel2d(x, y)", [12.0 - 0.1, 6.1 + 0.2])) != colors["body"]["Simulated"]
    page.close()
    agent.close()


def click_world(page, x, y):
    sx, sy = page.js("([x, y]) => iwsimViewer.worldToScreen(x, y)", [x, y])
    page.page.mouse.click(sx, sy)


def test_a_body_placed_from_the_page_is_seen_by_a_sonar_moved_and_deleted(browser, root):
    agent, url = corridor_with_agent(root, "watcher")
    page = Page(browser, url + "?view=2d")
    page.wait("iwsimViewer.world.robots.size === 1 && iwsimViewer.world.lab !== null")
    free = agent.next_values()[0]
    # sensor 0 is at (0.72, 0.24) on the chair: (12.72, 6.34), looking along +x; its cone sees the
    # corridor's walls at 1.14 m. A 0.6 m box at (13.5, 6.1) has its near face at 13.2: 0.48 m
    # ahead.
    assert abs(free - 0.48) > 0.5
    page.page.check("input[name=tool][value=box]")
    click_world(page, 13.5, 6.1)
    page.wait("iwsimViewer.world.robots.size === 2")
    assert abs(agent.next_values()[0] - 0.48) < 0.03
    body = page.js("[...iwsimViewer.world.robots.values()].find(r => r.id !== 1)")
    assert (body["width"], body["height"]) == (0.6, 0.6)
    assert abs(body["x"] - 13.5) < 0.03 and abs(body["y"] - 6.1) < 0.03  # a click lands on a pixel
    # drag it 0.5 m further: the reading follows
    page.page.check("input[name=tool][value=move]")
    a = page.js("([x, y]) => iwsimViewer.worldToScreen(x, y)", [13.5, 6.1])
    b = page.js("([x, y]) => iwsimViewer.worldToScreen(x, y)", [14.0, 6.1])
    page.page.mouse.move(*a)
    page.page.mouse.down()
    page.page.mouse.move((a[0] + b[0]) / 2, a[1], steps=4)
    page.page.mouse.move(*b, steps=4)
    page.page.mouse.up()
    page.wait("[...iwsimViewer.world.robots.values()].some(r => r.id !== 1 && Math.abs(r.x - 14) < 0.06)")
    assert abs(agent.next_values()[0] - 0.98) < 0.06
    moved = page.js("[...iwsimViewer.world.robots.values()].find(r => r.id !== 1)")
    assert moved["id"] == body["id"]  # moved, not removed and added again
    # delete it: the corridor is free again
    page.page.check("input[name=tool][value=delete]")
    click_world(page, 14.0, 6.1)
    page.wait("iwsimViewer.world.robots.size === 1", timeout=10000)
    assert abs(agent.next_values()[0] - free) < 0.03
    assert any("placed" in m["text"] for m in page.js("iwsimViewer.messages"))
    page.close()
    agent.close()


def test_the_keyboard_drives_a_chair_through_iwsimd(browser, root, tmp_path):
    _, server = vh.iwsimd("--lab", root / LIACC, "--realtime", "--autostart", "--no-noise")
    log = tmp_path / "manual.csv"
    _, url = vh.viewer("--server", "%s:%d" % server, "--drive", "12,6.1,0", "--drive-log", str(log))
    page = Page(browser, url + "?view=2d")
    page.wait("iwsimViewer.world.manual !== null && iwsimViewer.world.robots.size === 1")
    start = page.js("iwsimViewer.world.robots.get(iwsimViewer.world.manual)")
    page.page.keyboard.down("ArrowUp")
    page.wait("iwsimViewer.world.robots.get(iwsimViewer.world.manual).x > %r" % (start["x"] + 0.5))
    page.page.keyboard.up("ArrowUp")
    moved = page.js("iwsimViewer.world.robots.get(iwsimViewer.world.manual)")
    assert abs(moved["y"] - start["y"]) < 0.05 and abs(moved["dir"]) < 2  # straight ahead
    page.page.keyboard.down("a")  # left: counter-clockwise
    page.wait("iwsimViewer.world.robots.get(iwsimViewer.world.manual).dir > 20")
    page.page.keyboard.up("a")
    # released: the chair slows to a stop at the slew limit (1.0 of full power a second)
    page.page.wait_for_timeout(2000)
    a = page.js("iwsimViewer.world.robots.get(iwsimViewer.world.manual)")
    page.page.wait_for_timeout(500)
    b = page.js("iwsimViewer.world.robots.get(iwsimViewer.world.manual)")
    assert (a["x"], a["y"], a["dir"]) == (b["x"], b["y"], b["dir"]) and abs(b["v"]) < 1e-6
    # a page that goes away while the stick is forward: the chair stops all the same
    page.js("iwsimViewer.send({type: 'drive', x: 0, y: 1})")
    page.close()
    time.sleep(2.5)
    s1 = get_json(url + "status")["robots"][0]
    time.sleep(0.5)
    s2 = get_json(url + "status")["robots"][0]
    assert (s1["x"], s1["y"]) == (s2["x"], s2["y"])
    rows = log.read_text().splitlines()
    assert rows[0].startswith("cycle,stick_x,stick_y,left,right") and len(rows) > 20
    assert any(r.split(",")[2] == "1.000" for r in rows[1:])  # stick_y: forward, full


def test_replay_of_a_run_log_shows_the_logged_pose_at_the_scrubbed_time(browser, root, tmp_path, iwsim):
    log = tmp_path / "slalom.csv"
    iwsim("run", root / SLALOM, "--quiet", "--log", log, check=0)
    rows = [line.split(",") for line in log.read_text().splitlines()]
    head, rows = rows[0], rows[1:]
    col = {h: i for i, h in enumerate(head)}
    _, url = vh.viewer("--replay", str(log), "--scenario", str(root / SLALOM))
    page = Page(browser, url + "?view=2d")
    page.wait("iwsimViewer.timeline !== null && iwsimViewer.world.robots.size === 1")
    colors = page.js("iwsimViewer.COLORS")
    end = float(rows[-1][col["t"]])  # the run's last logged time (the firmware's, not fixed here)
    for t in (0.0, 12.34, 30.0, end):
        page.js("(t) => iwsimViewer.seek(t)", t)
        row = [r for r in rows if float(r[col["t"]]) <= t + 1e-9][-1]
        r = page.js("iwsimViewer.world.robots.get(1)")
        assert (r["x"], r["y"], r["dir"]) == (float(row[col["x"]]), float(row[col["y"]]), float(row[col["dir_deg"]]))
        assert r["sensors"][0]["value"] == float(row[col["s0_value"]])
        p = body_point(r, 0.0, 0.2)
        assert hexcolor(page.js("([x, y]) => iwsimViewer.pixel2d(x, y)", list(p))) == colors["body"]["Simulated"]
    # the slider scrubs too; play moves on at the chosen speed
    page.js("() => { const s = document.getElementById('scrub'); s.value = '500'; s.dispatchEvent(new Event('input')); }")
    assert abs(page.js("iwsimViewer.timeline.t") - end / 2) < 0.1
    page.page.select_option("#speed", "10")
    t0 = page.js("iwsimViewer.timeline.t")
    page.page.click("#play")
    page.page.wait_for_timeout(1000)
    page.page.click("#play")
    assert page.js("iwsimViewer.timeline.t") - t0 > 5
    page.page.click("#step-fwd")
    page.shot("replay.png")
    page.close()


def test_replay_of_a_bridge_capture(browser, root, tmp_path):
    import test_bridge
    cap = tmp_path / "run.lcmlog"
    test_bridge.run_lockstep(root, tmp_path, 60, "--capture", str(cap))
    lcm, types = iwsimd_harness.lcm_types()
    poses = [types.pose_t.decode(e.data) for e in lcm.EventLog(str(cap), "r") if e.channel == "IWSIM/1/POSE"]
    _, url = vh.viewer("--replay", str(cap), "--scenario", str(root / SLALOM))
    page = Page(browser, url + "?view=2d")
    page.wait("iwsimViewer.timeline !== null && iwsimViewer.world.robots.size === 1")
    p = poses[40]
    page.js("(t) => iwsimViewer.seek(t)", p.utime / 1e6)
    r = page.js("iwsimViewer.world.robots.get(1)")
    assert (r["x"], r["y"]) == (p.x, p.y) and r["dir"] == pytest.approx(math.degrees(p.dir), abs=1e-9)
    assert page.js("iwsimViewer.timeline.frames.length") == len(poses)
    page.close()


def test_the_demo_shows_the_slalom_live_and_ctrl_c_ends_everything(tmp_path):
    import signal
    import subprocess
    build = os.path.dirname(os.path.dirname(os.environ["IWSIMD"]))
    http = iwsimd_harness.free_port()
    env = dict(os.environ, BUILD=build, VIEW_HTTP="127.0.0.1:%d" % http, IWSIMD_PORT=str(iwsimd_harness.free_port()))
    p = subprocess.Popen(["bash", str(vh.ROOT / "tools" / "demo"), "--view"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env, start_new_session=True)
    try:
        lines = [p.stdout.readline() for _ in range(2)]
        assert "press Start on the page" in lines[0] and "http://127.0.0.1:%d/" % http in lines[1], lines
        deadline = time.monotonic() + 10
        while not get_json("http://127.0.0.1:%d/status" % http)["robots"]:
            assert time.monotonic() < deadline
            time.sleep(0.1)
        s = get_json("http://127.0.0.1:%d/status" % http)
        assert s["connected"] and s["robots"][0]["name"] == "WheelChair1"
    finally:
        os.killpg(p.pid, signal.SIGINT)
        p.communicate(timeout=20)
    with pytest.raises(urllib.error.URLError):
        get_json("http://127.0.0.1:%d/status" % http)


def test_start_and_stop_from_the_page(browser, standing_slalom):
    server, url = standing_slalom
    page = Page(browser, url + "?view=2d")
    page.wait("iwsimViewer.world.robots.size === 1")
    time.sleep(0.5)
    assert page.js("iwsimViewer.world.time") == 0 and page.page.inner_text("#cycle") == "0"
    page.page.click("#start")
    page.wait("iwsimViewer.world.time > 5")
    page.page.click("#stop")
    time.sleep(0.5)
    t = page.js("iwsimViewer.world.time")
    time.sleep(0.5)
    assert page.js("iwsimViewer.world.time") == t and page.page.inner_text("#cycle") == str(t)
    assert float(page.page.inner_text("#sim-time")) == pytest.approx(t * 0.1, abs=0.051)  # the scenario's dt
    page.close()


def test_a_door_opens_in_3d_drawn_with_the_door_model(browser, root):
    _, server = vh.iwsimd("--scenario", root / "maps/scenarios/door.xml", "--realtime", "--autostart", "--speed", "4")
    _, url = vh.viewer("--server", "%s:%d" % server)
    page = Page(browser, url + "?view=3d&camera=free&robot=2")
    page.wait("iwsimViewer.world.robots.size === 2")
    page.wait("Math.abs(iwsimViewer.world.robots.get(1).dir) > 30", timeout=30000)  # swinging open
    kinds = page.js("[...iwsimViewer.view3d.batches.entries()].filter(([k, b]) => b.mesh.count > 0).map(([k]) => k)")
    assert any(k.startswith("/models/door_hi.stl|") for k in kinds) and any(k.startswith("/models/chair_hi.stl|") for k in kinds)
    page.shot("3d_door.png")
    page.close()


def test_a_gamepad_drives_the_manual_chair(browser, root):
    _, server = vh.iwsimd("--scenario", root / "maps/scenarios/manual_slalom.xml", "--realtime", "--autostart",
                          "--no-noise")
    _, url = vh.viewer("--server", "%s:%d" % server, "--drive", "10,6.1,0")
    # No gamepad is plugged into this machine: the page is given one through the Gamepad API's
    # getGamepads, its left stick pushed forward.
    pad = """navigator.getGamepads = () => [window.__stick ?
        {id: 'test pad', axes: window.__stick, buttons: []} : null];"""
    page = Page(browser, url + "?view=3d&camera=first", init_script=pad)
    page.wait("iwsimViewer.world.manual !== null && iwsimViewer.world.robots.size === 1")
    x0 = page.js("iwsimViewer.world.robots.get(iwsimViewer.world.manual).x")
    page.js("window.__stick = [0, -1]")  # up on a stick is -1
    page.wait("iwsimViewer.world.robots.get(iwsimViewer.world.manual).x > %r" % (x0 + 0.5))
    page.js("window.__stick = [0.05, 0.05]")  # inside the dead zone: at rest
    r = page.js("iwsimViewer.world.robots.get(iwsimViewer.world.manual)")
    assert abs(r["y"] - 6.1) < 0.05 and abs(r["dir"]) < 2
    assert page.js("iwsimViewer.world.checkpoints.length") == 0  # no --scenario given to the viewer
    page.close()


def test_iwsimd_moves_a_viewers_body_to_a_free_pose_only(root):
    p, server = vh.iwsimd("--scenario", root / SLALOM, "--realtime", "--json")
    v = iwclient.Agent(server, "<View/>")

    def answer(timeout=5.0):
        """The next datagram that is not a status (the statuses keep coming every cycle)."""
        deadline = time.monotonic() + timeout
        while True:
            assert time.monotonic() < deadline, "no answer from the server"
            r, _ = v.receive()
            if r.tag != "Robot":
                return r
    v.send('<AddBody><Robot Name="box" Width="0.6" Height="0.6" X="13" Y="6.1" DIR="0"/></AddBody>')
    a = answer()
    assert a.tag == "BodyAdded"
    body = int(a.get("Id"))
    v.send('<MoveBody Id="%d" X="14.5" Y="6.2" DIR="30"/>' % body)
    a = answer()
    assert a.tag == "BodyMoved" and int(a.get("Id")) == body
    deadline = time.monotonic() + 5
    while True:
        r = v.receive_root("Robot")
        pos = r.find("Position")
        if int(r.get("Id")) == body and float(pos.get("X")) == 14.5:
            break
        assert time.monotonic() < deadline
    assert float(pos.get("Y")) == 6.2 and float(pos.get("Dir")) == pytest.approx(30)
    for move, why in (('X="12" Y="5.06" DIR="0"', "would touch a wall"),  # across the corridor's wall
                      ('X="10.2" Y="6.1" DIR="0"', "would touch"),  # onto the chair standing there
                      ('X="1e9" Y="6.1" DIR="0"', "beyond 1e7 m")):  # no pose a robot may take
        v.send('<MoveBody Id="%d" %s/>' % (body, move))
        a = answer()
        assert a.tag == "BodyRefused" and why in a.get("Reason"), (move, a.attrib)
    v.send('<MoveBody Id="1" X="25" Y="6.1" DIR="0"/>')  # the scenario's chair is no body
    a = answer()
    assert a.tag == "BodyRefused" and "not a body a viewer added" in a.get("Reason")
    for bad in ('<MoveBody Id="%d" X="nan" Y="6" DIR="0"/>' % body, '<MoveBody Id="1.5" X="1" Y="6" DIR="0"/>',
                '<MoveBody Id="%d" X="14" Y="6"/>' % body):
        v.send(bad)
    v.send('<Robot Id="%d" Removed="Yes"/>' % body)
    time.sleep(0.3)
    v.send('<MoveBody Id="%d" X="14" Y="6.1" DIR="0"/>' % body)  # gone: no longer a body
    a = answer()
    assert a.tag == "BodyRefused" and "not a body a viewer added" in a.get("Reason")
    p.send_signal(15)
    out, _ = p.communicate(timeout=20)
    s = json.loads(out)
    assert s["bodies_added"] == 1 and s["bodies_moved"] == 1 and s["malformed"] == 3


def test_a_door_leaf_placed_from_the_page_is_drawn_as_a_door_in_3d(browser, root):
    _, server = vh.iwsimd("--lab", root / LIACC, "--realtime", "--autostart")
    _, url = vh.viewer("--server", "%s:%d" % server)
    page = Page(browser, url + "?view=2d")
    page.wait("iwsimViewer.world.lab !== null")
    page.page.check("input[name=tool][value=door]")
    assert page.page.input_value("#body-w") == "0.9" and page.page.input_value("#body-h") == "0.05"
    page.page.fill("#body-dir", "90")
    click_world(page, 15.0, 6.1)
    page.wait("iwsimViewer.world.robots.size === 1")
    r = page.js("[...iwsimViewer.world.robots.values()][0]")
    assert (r["width"], r["height"], r["dir"]) == (0.9, 0.05, 90)
    page.js("iwsimViewer.setView('3d')")
    page.wait("iwsimViewer.view3d !== null && [...iwsimViewer.view3d.batches.values()].some(b => b.mesh.count > 0)")
    page.page.wait_for_timeout(500)  # the door model loads
    kinds = page.js("[...iwsimViewer.view3d.batches.entries()].filter(([k, b]) => b.mesh.count > 0).map(([k]) => k)")
    assert len(kinds) == 1 and kinds[0].startswith("/models/door_hi.stl|") and kinds[0].endswith("|door"), kinds
    page.close()

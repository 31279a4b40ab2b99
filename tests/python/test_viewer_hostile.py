# SPDX-License-Identifier: MIT
"""tools/viewer under hostile input: pages of other sites, garbage over the WebSocket, a server
that sends broken statuses and unknown robot types, broken STL files and logs. Each gets a clear
message and is counted; nothing else breaks."""
import asyncio
import json
import os
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request

import pytest

import iwsimd_harness
import viewer_harness as vh
from viewer_harness import Page
from test_viewer import browser, get_json  # noqa: F401  (the module's browser fixture)

SLALOM = "maps/scenarios/liacc_slalom.xml"
sys.path.insert(0, str(vh.ROOT / "tools"))
from viewer_lib import models  # noqa: E402


def run_async(coro):
    """asyncio.run in a thread of its own: Playwright's sync API keeps a loop running in this one
    once a browser test of the module has started it."""
    out = {}

    def target():
        try:
            out["result"] = asyncio.run(coro)
        except BaseException as e:  # handed back to the test
            out["error"] = e
    t = threading.Thread(target=target)
    t.start()
    t.join(60)
    if "error" in out:
        raise out["error"]
    return out["result"]


def http_status(url, headers):
    req = urllib.request.Request(url, headers=headers)
    try:
        with urllib.request.urlopen(req, timeout=10) as r:
            return r.status
    except urllib.error.HTTPError as e:
        return e.code


async def ws_session(url, origin, messages):
    """Opens /ws with this Origin, sends the messages, returns (HTTP status, answers)."""
    import aiohttp
    ws_url = url.replace("http://", "ws://") + "ws"
    async with aiohttp.ClientSession() as s:
        try:
            ws = await s.ws_connect(ws_url, headers={"Origin": origin})
        except aiohttp.WSServerHandshakeError as e:
            return e.status, []
        answers = []
        hello = json.loads((await ws.receive(timeout=10)).data)
        assert hello["type"] == "hello"
        for m in messages:
            if isinstance(m, bytes):
                await ws.send_bytes(m)
            else:
                await ws.send_str(m)
        await ws.send_str(json.dumps({"type": "ping", "seq": 7}))
        while True:
            msg = await ws.receive(timeout=10)
            if msg.type != aiohttp.WSMsgType.TEXT:
                answers.append(("closed", msg.type))
                break
            a = json.loads(msg.data)
            if a["type"] == "frame":
                continue
            answers.append(a)
            if a["type"] == "pong":
                break
        await ws.close()
        return 101, answers


@pytest.fixture
def live(root):
    _, server = vh.iwsimd("--scenario", root / SLALOM, "--realtime")
    _, url = vh.viewer("--server", "%s:%d" % server)
    deadline = time.monotonic() + 10
    while not get_json(url + "status")["robots"]:
        assert time.monotonic() < deadline, "the viewer never heard the server"
        time.sleep(0.05)
    return url


def test_other_sites_pages_and_hosts_are_refused(live):
    url = live
    host = url.split("//")[1].rstrip("/")
    assert http_status(url + "status", {}) == 200
    assert http_status(url + "status", {"Host": "evil.example:80"}) == 403  # DNS rebinding
    status, _ = run_async(ws_session(url, "http://evil.example", []))
    assert status == 403
    status, _ = run_async(ws_session(url, "null", []))
    assert status == 403
    status, answers = run_async(ws_session(url, "http://" + host, []))
    assert status == 101 and answers[-1] == {"type": "pong", "seq": 7}
    s = get_json(url + "status")
    assert s["refused_from_pages"] == 2 and "evil.example" in s["last_refusals"][0]


GARBAGE = [
    "not json at all",
    "[1, 2, 3]",
    json.dumps({"type": "rm -rf /"}),
    json.dumps({"type": "add_body", "kind": "box", "width": 1, "height": 1, "x": 1, "y": 1}),  # no dir
    '{"type": "add_body", "kind": "box", "width": NaN, "height": 1, "x": 1, "y": 1, "dir": 0}',
    json.dumps({"type": "add_body", "kind": "../../etc/passwd", "width": 1, "height": 1, "x": 1, "y": 1, "dir": 0}),
    json.dumps({"type": "add_body", "kind": "box", "width": 1e9, "height": 1, "x": 1, "y": 1, "dir": 0}),
    json.dumps({"type": "remove", "id": "1; DROP"}),
    json.dumps({"type": "remove", "id": 1.5}),
    json.dumps({"type": "drive", "x": 0, "y": 1, "file": "/etc/passwd"}),
    json.dumps({"type": "drive", "x": True, "y": 0}),
    json.dumps({"type": "drive", "x": 0, "y": 0.5}),  # well formed, but no manual chair here
    json.dumps({"type": "move_body", "id": 1, "x": 1, "y": 1, "dir": 0}),  # the chair is no placed body
    b"\x00\x01binary",
]


def test_garbage_over_the_websocket_is_refused_with_a_message_each_and_counted(live):
    url = live
    host = url.split("//")[1].rstrip("/")
    status, answers = run_async(ws_session(url, "http://" + host, GARBAGE))
    assert status == 101
    refused = [a for a in answers if a["type"] == "refused"]
    assert len(refused) == len(GARBAGE), answers
    texts = [a["message"] for a in refused]
    assert "not JSON" in texts[0] and "JSON object" in texts[1] and "unknown message type" in texts[2]
    assert "missing dir" in texts[3] and "NaN is not a number" in texts[4] and "kind must be one of" in texts[5]
    assert "outside" in texts[6] and "must be a number" in texts[7] and "whole number" in texts[8]
    assert "unexpected field file" in texts[9] and "must be a number" in texts[10]
    assert "no manual chair" in texts[11] and "not a body placed from a page" in texts[12] and "binary" in texts[13]
    # an oversized message closes that page's socket, not the server
    status, answers = run_async(ws_session(url, "http://" + host, ["x" * 100000]))
    assert answers and answers[-1][0] == "closed"
    s = get_json(url + "status")
    assert s["refused_from_pages"] >= len(GARBAGE) and s["connected"] is True and len(s["robots"]) == 1


class FakeServer:
    """A UDP server speaking just enough of iwsimd's viewer protocol to send what it is told."""

    def __init__(self):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.port = self.sock.getsockname()[1]
        self.own = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.own.bind(("127.0.0.1", 0))
        self.viewer = None
        self.ready = threading.Event()
        threading.Thread(target=self.accept, daemon=True).start()

    def accept(self):
        data, self.viewer = self.sock.recvfrom(65536)
        assert data.startswith(b"<View")
        self.own.sendto(b'<Reply Status="Ok"><Parameters CycleTime="50"/></Reply>\0', self.viewer)
        self.ready.set()

    def send(self, data):
        self.ready.wait(10)
        self.own.sendto(data, self.viewer)


ROBOT = ('<Robot Name="r{id}" Id="{id}" Height="0.66" Width="1.04" CenterOfMovement="0.81" Type="{type}" '
         'Time="{t}" Score="100" Collisions="0" Collision="False" State="Running">'
         '<Position X="{x}" Y="6.1" Dir="0"/></Robot>\0')
LAB = (b'<Lab Name="fake" Width="20" Height="10"><Wall Height="1"><Corner X="5" Y="2"/><Corner X="6" Y="2"/>'
       b'<Corner X="6" Y="3"/></Wall></Lab>\0')
BAD_FROM_SERVER = [
    b"<Robot Name=\0",                                                       # not XML
    ROBOT.format(id=3, type="Simulated", t=1, x="nan").encode(),              # a NaN
    ROBOT.format(id=4, type="Simulated", t=1, x="1e400").encode(),            # beyond a double
    ROBOT.format(id=0, type="Simulated", t=1, x="2").encode(),                # Id 0
    b'<!DOCTYPE r [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;">]><Robot Name="&b;" Id="5"/>\0',
    b"<Robot Id=\"6\"><Position X=\"1\" Y=\"1\"/>" + b"<IRSensor Id=\"1\"/>" * 65 + b"</Robot>\0",  # 65 sensors
    b'<Robot Id="7" Name="x"/>\0',                                           # no Position
    b"<Surprise/>\0",
    b'<Lab Name="x" Width="10" Height="10"><Wall><Corner X="1" Y="1"/></Wall></Lab>\0',  # one corner
]


def test_a_server_sending_broken_statuses_and_unknown_types_is_shown_not_fatal(browser, root):  # noqa: F811
    fake = FakeServer()
    _, url = vh.viewer("--server", "127.0.0.1:%d" % fake.port)
    page = Page(browser, url + "?view=2d")
    fake.send(LAB)
    # The page is told of the server's errors as they come, so it must be connected first: on a
    # busy machine it used to connect after they were sent (and its hello carries only the lab).
    page.wait("iwsimViewer.world.lab !== null && iwsimViewer.world.lab.name === 'fake'")
    fake.send(ROBOT.format(id=1, type="Simulated", t=1, x="10").encode())
    fake.send(ROBOT.format(id=2, type="Hovercraft", t=1, x="14").encode())
    for bad in BAD_FROM_SERVER:
        fake.send(bad)
    fake.send(ROBOT.format(id=1, type="Simulated", t=2, x="11").encode())
    page.wait("iwsimViewer.world.robots.size === 2 && iwsimViewer.world.robots.get(1).x === 11")
    page.wait("iwsimViewer.messages.length >= %d" % (len(BAD_FROM_SERVER) + 1))
    assert page.js("iwsimViewer.world.robots.get(2).type") == "Unknown"
    texts = [m["text"] for m in page.js("iwsimViewer.messages")]
    assert any('unknown type "Hovercraft"' in t for t in texts)
    server_msgs = [t for t in texts if t.startswith("from the server:")]
    assert len(server_msgs) == len(BAD_FROM_SERVER), server_msgs
    assert any("not a number" in t or "outside" in t for t in server_msgs)
    assert any("DOCTYPE" in t for t in server_msgs) and any("65 sensors" in t for t in server_msgs)
    assert any("<Surprise>" in t for t in server_msgs) and any("has no <Position>" in t for t in server_msgs)
    assert page.js("iwsimViewer.world.lab.name") == "fake"  # the broken Lab did not replace it
    colors = page.js("iwsimViewer.COLORS")
    page.js("iwsimViewer.zoomTo(14, 6.1, 100)")
    px = page.js("iwsimViewer.pixel2d(14.3, 6.3)")
    assert "#%02x%02x%02x" % tuple(px[:3]) == colors["body"]["Unknown"]
    s = get_json(url + "status")
    assert sum(s["server_errors"].values()) == len(BAD_FROM_SERVER) and s["server_errors"]["malformed"] == len(BAD_FROM_SERVER) - 1
    assert s["server_errors"]["unknown"] == 1
    page.close()


def run_viewer(*args):
    return subprocess.run([vh.PYTHON, vh.VIEWER, "--http", "127.0.0.1:0", "--iwsim", os.environ["IWSIM"], *args],
                          capture_output=True, text=True, timeout=60)


def test_broken_models_and_logs_are_refused_naming_the_file(root, tmp_path):
    short = tmp_path / "short.stl"
    short.write_bytes(b"\0" * 80 + (1000).to_bytes(4, "little") + b"\0" * 50)
    p = run_viewer("--server", "127.0.0.1:1", "--model", "WheelChair1=%s" % short)
    assert p.returncode == 2 and "%s: neither a binary STL" % short in p.stderr
    ascii_bad = tmp_path / "bad.stl"
    ascii_bad.write_text("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 zero 0\n")
    p = run_viewer("--server", "127.0.0.1:1", "--model", "id:1=%s" % ascii_bad)
    assert p.returncode == 2 and "%s:5: a vertex needs three finite numbers" % ascii_bad in p.stderr
    p = run_viewer("--server", "127.0.0.1:1", "--model", "nofile")
    assert p.returncode == 2 and "NAME=FILE.stl" in p.stderr
    log = tmp_path / "run.csv"
    log.write_text("t,robot,x,y,dir_deg\n0,1,10,6.1,0\n0.1,1,10,inf,0\n")
    p = run_viewer("--replay", str(log), "--scenario", str(root / SLALOM))
    assert p.returncode == 2 and "%s:3: 'inf' is outside" % log in p.stderr
    log.write_text("t,robot,x,y,dir_deg\n0.2,1,10,6.1,0\n0.1,1,10,6.1,0\n")
    p = run_viewer("--replay", str(log), "--scenario", str(root / SLALOM))
    assert p.returncode == 2 and "%s:3: time 0.1 goes back" % log in p.stderr
    log.write_text("x,y\n1,2\n")
    p = run_viewer("--replay", str(log), "--scenario", str(root / SLALOM))
    assert p.returncode == 2 and "not an iwsim run --log CSV" in p.stderr
    p = run_viewer("--replay", str(log), "--scenario", str(tmp_path / "missing.xml"))
    assert p.returncode == 2 and "missing.xml" in p.stderr


def test_a_users_stl_binary_or_ascii_draws_a_robot(browser, root, tmp_path):  # noqa: F811
    tri = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\nvertex 0 1 1\nendloop\nendfacet\n"
    ascii_stl = tmp_path / "wedge.stl"
    ascii_stl.write_text("solid wedge\n" + tri * 2 + "endsolid wedge\n")
    _, server = vh.iwsimd("--scenario", root / SLALOM, "--realtime")
    _, url = vh.viewer("--server", "%s:%d" % server, "--model", "WheelChair1=%s" % ascii_stl)
    page = Page(browser, url + "?view=3d&camera=third&robot=1")
    page.wait("iwsimViewer.world.robots.size === 1")
    page.page.wait_for_timeout(1500)
    assert not [m for m in page.js("iwsimViewer.messages") if m["error"]]
    with urllib.request.urlopen(url + "models/user/0.stl", timeout=10) as r:
        assert r.read() == ascii_stl.read_bytes()
    page.shot("3d_user_model.png")
    page.close()


def test_the_shipped_models_are_what_the_generator_makes():
    for name in models.SHIPPED:
        path = vh.ROOT / "tools" / "viewer_web" / "models" / (name + ".stl")
        assert path.read_bytes() == models.shipped_bytes(name), name
        assert models.check_stl(str(path)) > 10
    # two levels of detail: the high one has more triangles
    assert len(models.chair("hi")) > 3 * len(models.chair("lo")) and len(models.door("hi")) > len(models.door("lo"))


def test_pages_beyond_the_limit_are_refused_and_a_closed_one_frees_its_place(live):
    import aiohttp
    from viewer_lib import web as viewer_web
    url = live
    host = url.split("//")[1].rstrip("/")

    async def run():
        async with aiohttp.ClientSession() as s:
            socks = [await s.ws_connect(url.replace("http", "ws") + "ws", headers={"Origin": "http://" + host})
                     for _ in range(viewer_web.MAX_PAGES)]
            with pytest.raises(aiohttp.WSServerHandshakeError) as e:
                await s.ws_connect(url.replace("http", "ws") + "ws", headers={"Origin": "http://" + host})
            assert e.value.status == 503
            await socks.pop().close()
            await asyncio.sleep(0.3)
            again = await s.ws_connect(url.replace("http", "ws") + "ws", headers={"Origin": "http://" + host})
            assert json.loads((await again.receive(timeout=10)).data)["type"] == "hello"
            for w in socks + [again]:
                await w.close()
    run_async(run())
    s = get_json(url + "status")
    assert any("beyond the 64 open pages" in m for m in s["last_refusals"])

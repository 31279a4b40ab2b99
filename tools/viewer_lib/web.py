# SPDX-License-Identifier: MIT
"""The viewer's HTTP and WebSocket server (aiohttp): serves the page (tools/viewer_web/src), the
three.js files from the project's node_modules, the models, GET /status and GET /replay, and
pushes the world to every open page over /ws.

Only requests naming this server as their Host are served (a page of another site reaching
loopback by DNS rebinding is refused), and a WebSocket is accepted only from a page this server
served (its Origin is this server's own address)."""
import asyncio
import json
import os

from aiohttp import web, WSMsgType

from . import commands, driver, models
from .hub import Hub
from .world_link import WorldLink

HERE = os.path.dirname(os.path.abspath(__file__))
WEB = os.path.join(os.path.dirname(HERE), "viewer_web")
FRAME_PERIOD_S = 1 / 30        # at most this often a frame goes to the pages (newest state)
MAX_PLACED = 10000             # bodies placed from pages that the viewer remembers (for moves)
MAX_PAGES = 64                 # open WebSockets; more are refused (each holds a sender and a queue)


class Viewer:
    def __init__(self, http_host, http_port, server=None, replay=None, scenario=None, user_models=None,
                 drive=None, drive_log=None):
        """server: (host, port) of iwsimd for a live view; replay: a loaded replay (replay.load);
        scenario: `iwsim scenario info` of the live world (checkpoints), or None;
        user_models: {robot name or "id:N": path}; drive: (x, y, dir_deg) to register a manual
        chair at start."""
        self.http_host, self.http_port = http_host, http_port
        self.server = server
        self.replay = replay
        self.replay_json = None
        self.scenario = scenario
        self.user_models = dict(user_models or {})
        self.drive_at = drive
        self.drive_log = drive_log
        self.hub = None
        self.link = None
        self.manual = None
        self.dirty = False
        self.refused = 0
        self.last_refusals = []
        self.placed = {}           # body id -> what the page asked for (its kind and size)
        self.allowed_hosts = set()
        self.runner = None

    # the world link's and the manual chair's events
    def on_event(self, kind, payload):
        if kind == "frame_dirty":
            self.dirty = True
        elif kind == "lab":
            self.broadcast({"type": "lab", "lab": payload})
        elif kind == "grid":
            self.broadcast({"type": "grid", "grid": payload})
        elif kind == "connected":
            self.broadcast({"type": "connected", "parameters": self.link.parameters})
        elif kind == "error":
            self.broadcast({"type": "server_error", **payload})
        elif kind == "body_added":
            req = payload.get("request") or {}
            self.placed[payload["id"]] = req
            if len(self.placed) > MAX_PLACED:  # bodies removed by others are never said gone
                self.placed.pop(next(iter(self.placed)))
            self.broadcast({"type": "body_added", "id": payload["id"], "kind": req.get("kind")})
        elif kind == "body_moved":
            self.broadcast({"type": "body_moved", "id": payload["id"]})
        elif kind == "body_refused":
            self.broadcast({"type": "refused", "message": "the server refused the body: %s" % payload["reason"]})
        elif kind == "manual":
            self.broadcast({"type": "manual", "id": payload["id"]})

    def broadcast(self, msg):
        if self.hub:
            self.hub.broadcast(json.dumps(msg))

    async def flush_frames(self):
        while True:
            await asyncio.sleep(FRAME_PERIOD_S)
            if self.link is None:
                continue
            self.link.flush()
            if self.dirty:
                self.dirty = False
                self.hub.frame(json.dumps({"type": "frame", "time": self.link.time, "robots": self.link.snapshot()}))

    # HTTP
    @web.middleware
    async def check_host(self, request, handler):
        if request.host not in self.allowed_hosts:
            raise web.HTTPForbidden(text="iwsim viewer: Host %r is not this server\n" % request.host[:100])
        return await handler(request)

    def hello(self):
        m = {"type": "hello", "mode": "replay" if self.replay else "live",
             "models": self.model_urls(), "manual": self.manual.id if self.manual else None}
        if self.link:
            m.update(connected=self.link.connected, lab=self.link.lab, grid=self.link.grid,
                     parameters=self.link.parameters)
        if self.scenario:
            m["checkpoints"] = self.scenario.get("checkpoints", [])
        return m

    def model_urls(self):
        urls = {n: "/models/%s.stl" % n for n in models.SHIPPED}
        for k, key in enumerate(sorted(self.user_models)):
            urls["user:" + key] = "/models/user/%d.stl" % k
        return urls

    async def page(self, request):
        return web.FileResponse(os.path.join(WEB, "src", "index.html"))

    async def status(self, request):
        robots = [{"id": r["id"], "name": r["name"], "type": r["type"], "x": r["x"], "y": r["y"], "dir": r["dir"],
                   "collisions": r["collisions"]} for r in (self.link.snapshot() if self.link else [])]
        body = {"mode": "replay" if self.replay else "live",
                "connected": bool(self.link and self.link.connected),
                "server": "%s:%d" % self.server if self.server else None,
                "time": self.link.time if self.link else None,
                "sim_time_s": (self.link.time * float(self.link.parameters.get("CycleTime", "0") or 0) / 1000.0)
                if self.link else None,
                "robots": robots, "statuses": self.link.statuses if self.link else 0,
                "server_errors": dict(self.link.errors) if self.link else {},
                "last_server_errors": list(self.link.last_errors) if self.link else [],
                "refused_from_pages": self.refused, "last_refusals": self.last_refusals,
                "manual": {"id": self.manual.id, "measures": self.manual.measures} if self.manual else None,
                **self.hub.counters()}
        if self.replay:
            body["replay"] = {"log": self.replay["log"], "frames": len(self.replay["frames"]),
                              "end": self.replay["frames"][-1][0]}
        return web.json_response(body)

    async def replay_data(self, request):
        if not self.replay:
            raise web.HTTPNotFound(text="not a replay\n")
        if self.replay_json is None:  # made once: a log of millions of rows takes seconds to write
            self.replay_json = json.dumps(self.replay).encode()
        return web.Response(body=self.replay_json, content_type="application/json")

    async def user_model(self, request):
        try:
            k = int(request.match_info["n"])
            key = sorted(self.user_models)[k]
        except (ValueError, IndexError):
            raise web.HTTPNotFound() from None
        return web.FileResponse(self.user_models[key])

    async def shipped_model(self, request):
        name = request.match_info["name"]
        if name not in models.SHIPPED:
            raise web.HTTPNotFound()
        return web.FileResponse(os.path.join(WEB, "models", name + ".stl"))

    # WebSocket
    async def websocket(self, request):
        origin = request.headers.get("Origin", "")
        if origin not in {"http://" + h for h in self.allowed_hosts}:
            self.refuse("a WebSocket from origin %r (not a page of this server)" % origin[:100])
            raise web.HTTPForbidden(text="iwsim viewer: origin not allowed\n")
        if len(self.hub.pages) >= MAX_PAGES:
            self.refuse("a WebSocket beyond the %d open pages" % MAX_PAGES)
            raise web.HTTPServiceUnavailable(text="iwsim viewer: %d pages are open already\n" % MAX_PAGES)
        ws = web.WebSocketResponse(max_msg_size=commands.MAX_MESSAGE, heartbeat=None)
        await ws.prepare(request)
        page = self.hub.add(ws, request.remote)
        page.put(json.dumps(self.hello()))
        try:
            async for msg in ws:
                if msg.type == WSMsgType.TEXT:
                    self.command(page, msg.data)
                elif msg.type == WSMsgType.BINARY:
                    self.answer_refusal(page, "binary WebSocket messages are not accepted")
                elif msg.type == WSMsgType.ERROR:
                    self.refuse("a WebSocket error: %s" % ws.exception())
        finally:
            self.hub.remove(page)
        return ws

    def refuse(self, message):
        self.refused += 1
        self.last_refusals = (self.last_refusals + [message])[-20:]

    def answer_refusal(self, page, message):
        self.refuse(message)
        page.put(json.dumps({"type": "refused", "message": message}))

    def command(self, page, text):
        try:
            c = commands.parse(text)
        except commands.Refused as e:
            return self.answer_refusal(page, str(e))
        t = c["type"]
        if t == "ping":
            return page.put(json.dumps({"type": "pong", "seq": c["seq"]}))
        if self.link is None or not self.link.connected:
            return self.answer_refusal(page, "%s: no world server is connected (a replay takes no commands)" % t)
        if t == "start":
            self.link.start()
        elif t == "stop":
            self.link.stop()
        elif t == "remove":
            self.link.remove(c["id"])
            self.placed.pop(c["id"], None)
        elif t == "add_body":
            self.link.add_body(c["kind"], c["width"], c["height"], c["x"], c["y"], c["dir"], c["kind"])
        elif t == "move_body":
            # iwsimd's MoveBody: the body keeps its Id; the server refuses a pose that is not free.
            if c["id"] not in self.placed:
                return self.answer_refusal(page, "move_body: %d is not a body placed from a page" % c["id"])
            self.link.move_body(c["id"], c["x"], c["y"], c["dir"])
        elif t == "drive":
            if self.manual is None:
                return self.answer_refusal(page, "drive: there is no manual chair (place one first)")
            self.manual.set_stick(c["x"], c["y"])
        elif t == "spawn_manual":
            if self.manual is not None:
                return self.answer_refusal(page, "spawn_manual: this viewer drives chair %s already" % self.manual.id)
            asyncio.ensure_future(self.start_manual(c["x"], c["y"], c["dir"]))

    async def start_manual(self, x, y, dir_deg):
        loop = asyncio.get_running_loop()
        reg = driver.prototype_registration("Manual", x, y, dir_deg)
        truth = lambda rid: self.link.robots.get(rid) if self.link else None
        _, self.manual = await loop.create_datagram_endpoint(
            lambda: driver.ManualChair(self.server, reg, self.on_event, self.drive_log, truth),
            local_addr=("127.0.0.1" if self.server[0].startswith("127.") else "0.0.0.0", 0))

    # life
    async def start(self):
        self.hub = Hub()
        loop = asyncio.get_running_loop()
        if self.server:
            _, self.link = await loop.create_datagram_endpoint(
                lambda: WorldLink(self.server, self.on_event),
                local_addr=("127.0.0.1" if self.server[0].startswith("127.") else "0.0.0.0", 0))
            if self.drive_at:
                await self.start_manual(*self.drive_at)
        app = web.Application(middlewares=[self.check_host], client_max_size=64 * 1024)
        app.router.add_get("/", self.page)
        app.router.add_get("/status", self.status)
        app.router.add_get("/replay", self.replay_data)
        app.router.add_get("/ws", self.websocket)
        app.router.add_get("/models/user/{n}.stl", self.user_model)
        app.router.add_get("/models/{name}.stl", self.shipped_model)
        app.router.add_static("/app/", os.path.join(WEB, "src"), follow_symlinks=False)
        three = os.path.join(WEB, "node_modules", "three")
        app.router.add_static("/vendor/three/build/", os.path.join(three, "build"), follow_symlinks=False)
        app.router.add_static("/vendor/three/addons/", os.path.join(three, "examples", "jsm"), follow_symlinks=False)
        self.runner = web.AppRunner(app, access_log=None)
        await self.runner.setup()
        site = web.TCPSite(self.runner, self.http_host, self.http_port)
        await site.start()
        self.http_port = site._server.sockets[0].getsockname()[1]
        names = {self.http_host} | ({"localhost", "127.0.0.1"} if self.http_host in ("127.0.0.1", "localhost") else set())
        self.allowed_hosts = {"%s:%d" % (n, self.http_port) for n in names}
        asyncio.ensure_future(self.flush_frames())
        return "http://%s:%d/" % (self.http_host, self.http_port)

    async def close(self):
        if self.manual:
            self.manual.close()
        if self.runner:
            await self.runner.cleanup()

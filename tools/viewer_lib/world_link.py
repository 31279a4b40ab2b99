# SPDX-License-Identifier: MIT
"""The viewer's link to iwsimd: registers as a viewer (<View Detail="Sensors"/>), asks for the lab
and the grid, reads every robot's status, and sends the page's commands (Start, Stop, removal,
AddBody). Runs in the asyncio loop; never waits for the server: UDP out, datagrams in as they come.

Everything the server sends is checked (status.py); a refused or broken datagram is counted and
reported through `on_event`, never fatal."""
import asyncio
import time
from xml.sax.saxutils import quoteattr

from . import status

# The protocol has no "removed" message to viewers: a removed robot simply stops appearing in the
# cycle's statuses. A robot missing from this many whole cycles in a row is gone (one lost
# datagram does not make a robot flicker).
GONE_AFTER_CYCLES = 3
REGISTER_EVERY_S = 1.0      # until the server answers (a viewer started before its server)
MAX_ROBOTS = 100000


class WorldLink(asyncio.DatagramProtocol):
    def __init__(self, server, on_event, detail=True):
        """server: (host, port); on_event(kind, payload) with kind "lab", "grid", "frame_dirty",
        "connected", "error", "body_added", "body_refused"."""
        self.server = server
        self.on_event = on_event
        self.detail = detail
        self.transport = None
        self.peer = None            # the server's socket for this viewer, after the Reply
        self.connected = False
        self.parameters = {}
        self.lab = None
        self.grid = []
        self.robots = {}            # id -> status dict: the last whole cycle's, what frames show
        self.cycle = {}             # id -> status dict: the cycle being received
        self.missing = {}           # id -> whole cycles in a row it was not in
        self.last_id = 0            # the last status's Id: the server sends a cycle in Id order
        self.cycle_time = None      # the Time of the cycle being received
        self.time = 0               # the newest status's Time (cycles)
        self.last_datagram = 0.0
        self.statuses = 0
        self.errors = {}            # message kind -> count
        self.last_errors = []       # the newest messages, for /status and the page
        self.pending_bodies = []    # AddBody requests waiting for their answer, oldest first

    # asyncio.DatagramProtocol
    def connection_made(self, transport):
        self.transport = transport
        self.register()

    def register(self):
        if self.peer is not None or self.transport is None or self.transport.is_closing():
            return
        self.transport.sendto(b'<View Detail="Sensors"/>' if self.detail else b"<View/>", self.server)
        asyncio.get_running_loop().call_later(REGISTER_EVERY_S, self.register)

    def datagram_received(self, data, addr):
        self.last_datagram = time.monotonic()
        if self.peer is None and addr[0] != self.server[0]:
            return self.error("stray", "a datagram from %s:%d, not the server" % addr)
        if self.peer is not None and addr != self.peer:
            return self.error("stray", "a datagram from %s:%d, not the server" % addr)
        try:
            root = status.parse_xml(data, "server datagram")
            self.dispatch(root, addr)
        except status.BadMessage as e:
            self.error("malformed", str(e))

    def error_received(self, exc):
        self.error("socket", "the server's port: %s" % exc)

    # what came in
    def dispatch(self, root, addr):
        tag = root.tag
        if tag == "Reply":
            if self.peer is not None:
                return  # the answer to a repeated registration: the first one counts
            if root.get("Status") != "Ok":
                return self.error("refused", "the server refused the viewer: %s" % root.get("Reason", "no reason"))
            self.peer = addr
            self.connected = True
            p = root.find("Parameters")
            self.parameters = dict(p.attrib) if p is not None else {}
            self.on_event("connected", None)
            self.send("<LabReq/>")
            self.send("<GridReq/>")
        elif tag == "Lab":
            self.lab = status.lab(root)
            self.on_event("lab", self.lab)
        elif tag == "LabRefused":
            self.error("refused", "the server cannot send its lab: %s" % root.get("Reason", ""))
        elif tag == "Grid":
            self.grid = status.grid(root)
            self.on_event("grid", self.grid)
        elif tag == "Robot":
            r = status.robot(root)
            if r["id"] <= self.last_id or r["time"] != self.cycle_time:
                self.end_cycle()  # a new cycle began: the one before is whole
            self.last_id, self.cycle_time = r["id"], r["time"]
            if r["id"] not in self.cycle and len(self.cycle) >= MAX_ROBOTS:
                return self.error("too_many", "more than %d robots: %d not shown" % (MAX_ROBOTS, r["id"]))
            self.cycle[r["id"]] = r
            self.statuses += 1
        elif tag == "BodyAdded":
            req = self.pending_bodies.pop(0) if self.pending_bodies else None
            self.on_event("body_added", {"id": status.integer(root, "Id", 1, 2**31 - 1), "request": req})
        elif tag == "BodyMoved":
            req = self.pending_bodies.pop(0) if self.pending_bodies else None
            self.on_event("body_moved", {"id": status.integer(root, "Id", 1, 2**31 - 1), "request": req})
        elif tag == "BodyRefused":
            req = self.pending_bodies.pop(0) if self.pending_bodies else None
            self.on_event("body_refused", {"reason": root.get("Reason", "")[:400], "request": req})
        else:
            self.error("unknown", "the server sent <%s>, which a viewer does not expect" % tag[:40])

    def error(self, kind, message):
        self.errors[kind] = self.errors.get(kind, 0) + 1
        self.last_errors = (self.last_errors + [message])[-20:]
        self.on_event("error", {"kind": kind, "message": message})

    def end_cycle(self):
        """The cycle received so far is whole: it becomes what frames show. A robot missing from
        GONE_AFTER_CYCLES whole cycles in a row is gone."""
        if not self.cycle:
            return
        for rid in list(self.robots):
            if rid in self.cycle:
                self.missing.pop(rid, None)
            else:
                self.missing[rid] = self.missing.get(rid, 0) + 1
                if self.missing[rid] < GONE_AFTER_CYCLES:
                    self.cycle[rid] = self.robots[rid]
                else:
                    del self.missing[rid]
        self.robots, self.cycle = self.cycle, {}
        self.time = max(self.time, self.cycle_time or 0)
        self.on_event("frame_dirty", None)

    def flush(self):
        """A cycle that no later status has closed yet (the server's last, or a quiet moment)
        counts as whole once nothing has come for a while."""
        if self.cycle and time.monotonic() - self.last_datagram > 0.2:
            self.end_cycle()
            self.last_id = 0

    # what goes out
    def send(self, text):
        if self.transport is not None and self.peer is not None:
            self.transport.sendto(text.encode(), self.peer)

    def start(self):
        self.send("<Start/>")

    def stop(self):
        self.send("<Stop/>")

    def remove(self, robot_id):
        self.send('<Robot Id="%d" Removed="Yes"/>' % robot_id)

    def add_body(self, name, width, height, x, y, dir_deg, kind):
        """A body no agent drives (a box, a table, a door leaf), answered by BodyAdded or
        BodyRefused (matched in order: the server answers them in the order it reads them)."""
        self.pending_bodies = (self.pending_bodies + [{"name": name, "kind": kind}])[-256:]
        self.send("<AddBody><Robot Name=%s Width=\"%r\" Height=\"%r\" X=\"%r\" Y=\"%r\" DIR=\"%r\"/></AddBody>"
                  % (quoteattr(name), width, height, x, y, dir_deg))

    def move_body(self, robot_id, x, y, dir_deg):
        """Moves a body a viewer added (iwsimd's <MoveBody>): it keeps its Id; answered by
        BodyMoved, or BodyRefused when the pose is not free."""
        self.pending_bodies = (self.pending_bodies + [{"move": robot_id}])[-256:]
        self.send('<MoveBody Id="%d" X="%r" Y="%r" DIR="%r"/>' % (robot_id, x, y, dir_deg))

    def snapshot(self):
        return sorted(self.robots.values(), key=lambda r: r["id"])

# SPDX-License-Identifier: MIT
"""A small client for iwsimd (and the Ciber-Rato server): the Ciber-Rato / Intellwheels
XML-over-UDP protocol, written from ../shared/CIBERRATO-PROTOCOL.md.

    agent = Agent.robot(("127.0.0.1", 6000), '<Robot Name="a" Id="1"/>')
    m = agent.measures()              # a parsed <Measures>
    agent.actions(0.1, 0.1)           # <Actions LeftMotor RightMotor/>

Every datagram the server sends ends with a NUL; it is stripped here. Registration goes to the
server's port, everything after to the port the reply came from.
"""
import socket
from xml.sax.saxutils import escape as xml_escape
import xml.etree.ElementTree as ET


def address(text):
    """"HOST:PORT" as (host, port)."""
    host, port = text.rsplit(":", 1)
    return host, int(port)


def file_trace(path):
    """A trace hook (see Agent) writing each datagram on a line to `path`, "> xml" sent and
    "< xml" received; None without a path. The file is flushed line by line."""
    if not path:
        return None
    log = open(path, "w", buffering=1)
    return lambda way, text: log.write("%s %s\n" % (way, " ".join(text.split())))


def free_port():
    """A UDP port on 127.0.0.1 that nothing holds right now (for a server started next)."""
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


class Refused(Exception):
    pass


class Agent:
    def __init__(self, server, registration, timeout=5.0, trace=None):
        """trace(way, text), if given, sees every datagram: way ">" sent, "<" received."""
        self.trace = trace
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.timeout = timeout
        self.sock.settimeout(timeout)
        self._trace(">", registration)
        self.sock.sendto(registration.encode(), server)
        root, self.peer = self.receive()
        if root.tag != "Reply" or root.get("Status") != "Ok":
            raise Refused(root.get("Reason", ET.tostring(root, encoding="unicode")))
        self.parameters = root.find("Parameters")
        self.id = int(root.get("Id")) if root.get("Id") else None  # iwsimd says which robot

    @classmethod
    def robot(cls, server, registration, timeout=5.0, trace=None):
        return cls(server, registration, timeout, trace)

    @classmethod
    def viewer(cls, server, timeout=5.0, trace=None):
        return cls(server, "<View/>", timeout, trace)

    def _trace(self, way, data):
        if self.trace:
            self.trace(way, data if isinstance(data, str) else data.decode(errors="replace"))

    def receive(self):
        data, peer = self.sock.recvfrom(65536)
        self._trace("<", data.rstrip(b"\0"))
        if not data.endswith(b"\0"):
            raise ValueError("server datagram without its trailing NUL: %r" % data[:60])
        return ET.fromstring(data[:-1].decode()), peer

    def receive_root(self, tag):
        """The next datagram with this root (others, e.g. Robot status lines, are skipped)."""
        while True:
            root, _ = self.receive()
            if root.tag == tag:
                return root

    def drain(self):
        """Drops every datagram already waiting (a real-time server keeps sending)."""
        self.sock.setblocking(False)
        try:
            while True:
                self.sock.recvfrom(65536)
        except BlockingIOError:
            pass
        finally:
            self.sock.settimeout(self.timeout)

    def measures(self):
        return self.receive_root("Measures")

    def latest_measures(self):
        """The newest Measures: waits for one, then takes any that piled up behind it. An agent
        that answers once per cycle this way keeps a lockstep server in step with it (answering
        every queued Measures would answer, in effect, ones it has not seen yet)."""
        m = self.measures()
        self.sock.setblocking(False)
        try:
            while True:
                data, _ = self.sock.recvfrom(65536)
                self._trace("<", data.rstrip(b"\0"))
                root = ET.fromstring(data.rstrip(b"\0").decode())
                if root.tag == "Measures":
                    m = root
        except BlockingIOError:
            pass
        finally:
            self.sock.settimeout(self.timeout)
        return m

    def send(self, xml):
        self._trace(">", xml)
        self.sock.sendto(xml.encode() if isinstance(xml, str) else xml, self.peer)

    def actions(self, left=None, right=None, say=None, x=None, y=None, dir=None):
        attrs = ""
        if left is not None:
            attrs += ' LeftMotor="%g" RightMotor="%g"' % (left, right)
        if x is not None:
            attrs += ' X="%r" Y="%r" DIR="%r"' % (x, y, dir)
        body = "<Say>%s</Say>" % xml_escape(say) if say else ""  # any text, "]]>" included
        self.send("<Actions%s>%s</Actions>" % (attrs, body))

    def close(self):
        self.sock.close()


def ir_values(measures):
    """{sensor id: value} of a Measures."""
    return {int(e.get("Id")): float(e.get("Value")) for e in measures.iter("IRSensor")}

# SPDX-License-Identifier: MIT
"""The chair boards' serial protocol in Python (bridge/PROTOCOL.md): the twin of the C codec in
bridge/protocol, tested against the same vectors. For tools that inspect captures or play a
board.

    >>> frame = encode(Message(MOTORS, 7, {"left": 10000, "right": -2500, "enable": 1}))
    >>> [m.fields for m in Decoder().feed(frame)]
    [{'left': 10000, 'right': -2500, 'enable': 1}]

(tests/python/test_iwproto.py runs this example.)
"""
from dataclasses import dataclass, field
import struct

VERSION = 1
HELLO, MOTORS, REPORT_CONFIG, PROXIMITY, ENCODERS, INPUTS, STATUS = 0x01, 0x10, 0x11, 0x20, 0x21, 0x22, 0x23
PROX_OK, PROX_NO_ECHO, PROX_INVALID = 0, 1, 2
MAX_CHANNELS = 32
MAX_FRAME = 162

# type -> (struct format of the fixed body, field names)
_FIXED = {
    HELLO: ("<BBH", ("major", "minor", "board")),
    MOTORS: ("<hhB", ("left", "right", "enable")),
    REPORT_CONFIG: ("<HB", ("period", "mask")),
    ENCODERS: ("<Iii", ("time", "left", "right")),
    INPUTS: ("<IBhh", ("time", "bumper", "jx", "jy")),
    STATUS: ("<IHH", ("time", "flags", "faults")),
}


def crc16(data: bytes) -> int:
    """CRC-16/CCITT-FALSE: polynomial 0x1021, initial 0xFFFF, no reflection, no final xor."""
    crc = 0xFFFF
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


def cobs_encode(data: bytes) -> bytes:
    out, block = bytearray(), bytearray()
    for b in data:
        if b == 0:
            out += bytes([len(block) + 1]) + block
            block = bytearray()
        else:
            block.append(b)
            if len(block) == 254:
                out += b"\xff" + block
                block = bytearray()
    out += bytes([len(block) + 1]) + block
    return bytes(out)


def cobs_decode(data: bytes) -> bytes:
    out, i = bytearray(), 0
    while i < len(data):
        code = data[i]
        if code == 0 or i + code > len(data):
            raise ValueError("COBS error")
        out += data[i + 1:i + code]
        i += code
        if code != 0xFF and i < len(data):
            out.append(0)
    return bytes(out)


@dataclass
class Message:
    type: int
    sequence: int
    fields: dict = field(default_factory=dict)
    channels: list = field(default_factory=list)  # PROXIMITY: (kind, status, value)


def _body(m: Message) -> bytes:
    if m.type == PROXIMITY:
        if len(m.channels) > MAX_CHANNELS:
            raise ValueError("too many channels")
        body = struct.pack("<IB", m.fields["time"], len(m.channels))
        for kind, status, value in m.channels:
            body += struct.pack("<BBH", kind, status, value)
        return body
    fmt, names = _FIXED[m.type]
    return struct.pack(fmt, *(m.fields[n] for n in names))


def encode(m: Message) -> bytes:
    raw = struct.pack("<BBH", VERSION, m.type, m.sequence) + _body(m)
    raw += struct.pack("<H", crc16(raw))
    return cobs_encode(raw) + b"\x00"


class FrameError(ValueError):
    pass


def decode_frame(frame: bytes) -> Message:
    """One frame's content (without the delimiter)."""
    raw = cobs_decode(frame)
    if len(raw) < 6:
        raise FrameError("too short")
    if crc16(raw[:-2]) != struct.unpack("<H", raw[-2:])[0]:
        raise FrameError("CRC mismatch")
    version, mtype, seq = struct.unpack("<BBH", raw[:4])
    if version != VERSION:
        raise FrameError("other version")
    body = raw[4:-2]
    if mtype == PROXIMITY:
        if len(body) < 5 or body[4] > MAX_CHANNELS or len(body) != 5 + 4 * body[4]:
            raise FrameError("bad length")
        time, n = struct.unpack("<IB", body[:5])
        chans = [struct.unpack("<BBH", body[5 + 4 * k:9 + 4 * k]) for k in range(n)]
        return Message(mtype, seq, {"time": time}, chans)
    if mtype not in _FIXED:
        raise FrameError("unknown type")
    fmt, names = _FIXED[mtype]
    if len(body) != struct.calcsize(fmt):
        raise FrameError("bad length")
    return Message(mtype, seq, dict(zip(names, struct.unpack(fmt, body))))


class Decoder:
    """Streaming: feed bytes as they come; yields Messages; counts what it drops."""

    def __init__(self):
        self.buf = bytearray()
        self.overflow = False
        self.counters = {"frames": 0, "garbage_bytes": 0, "errors": 0, "oversize": 0}

    def feed(self, data: bytes):
        out = []
        for b in data:
            if b:
                if len(self.buf) < MAX_FRAME:
                    self.buf.append(b)
                else:
                    self.overflow = True
                    self.counters["garbage_bytes"] += 1
                continue
            if self.overflow:
                self.counters["oversize"] += 1
                self.counters["garbage_bytes"] += len(self.buf)
            elif self.buf:
                try:
                    out.append(decode_frame(bytes(self.buf)))
                    self.counters["frames"] += 1
                except ValueError:
                    self.counters["errors"] += 1
                    self.counters["garbage_bytes"] += len(self.buf)
            self.buf, self.overflow = bytearray(), False
        return out


def parse_vector_fields(mtype: int, text: str) -> Message:
    """The `fields` column of tests/data/protocol_vectors.txt."""
    fields, chans = {}, []
    for item in text.split():
        key, value = item.split("=", 1)
        if key == "ch":
            chans = [tuple(int(x) for x in c.split(":")) for c in value.split(",") if c]
        else:
            fields[key] = int(value)
    return Message(mtype, 0, fields, chans)


def merge(real, real_fresh, virt, virt_fresh):
    """The conservative merge (bridge/protocol/include/iwproto/merge.h), for checking captures:
    readings are (kind, status, value); returns the merged one."""
    kind = real[0]
    r = real_fresh and real[1] == PROX_OK
    v = virt_fresh and virt[1] == PROX_OK and virt[0] == kind
    if r or v:
        if r and v:
            nearer = min if kind == 0 else max
            return (kind, PROX_OK, nearer(real[2], virt[2]))
        return (kind, PROX_OK, real[2] if r else virt[2])
    if real_fresh and real[1] == PROX_NO_ECHO:
        return (kind, PROX_NO_ECHO, 0)
    return (kind, PROX_INVALID, 0)

# SPDX-License-Identifier: MIT
"""What a page may ask, checked before anything is done: a browser's message is hostile input.
A message is one JSON object of at most MAX_MESSAGE bytes with a known "type" and exactly the
fields that type takes, every number finite and within its range. Nothing from a page names a
file or reaches a shell."""
import json
import math

MAX_MESSAGE = 4096
MAX_COORD = 1e5        # m
MAX_BODY = 50.0        # m: a placed body's side

BODY_KINDS = {"box": (0.6, 0.6), "table": (1.2, 0.8), "door": (0.9, 0.05)}

# type -> {field: (kind, lo, hi)}
SCHEMA = {
    "start": {},
    "stop": {},
    "remove": {"id": ("int", 1, 2**31 - 1)},
    "add_body": {"kind": ("kind",), "width": ("num", 0.01, MAX_BODY), "height": ("num", 0.01, MAX_BODY),
                 "x": ("num", -MAX_COORD, MAX_COORD), "y": ("num", -MAX_COORD, MAX_COORD),
                 "dir": ("num", -360.0, 360.0)},
    "move_body": {"id": ("int", 1, 2**31 - 1), "x": ("num", -MAX_COORD, MAX_COORD),
                  "y": ("num", -MAX_COORD, MAX_COORD), "dir": ("num", -360.0, 360.0)},
    "drive": {"x": ("num", -1.0, 1.0), "y": ("num", -1.0, 1.0)},
    "spawn_manual": {"x": ("num", -MAX_COORD, MAX_COORD), "y": ("num", -MAX_COORD, MAX_COORD),
                     "dir": ("num", -360.0, 360.0)},
    "ping": {"seq": ("int", 0, 2**53)},
}


class Refused(ValueError):
    pass


def _no_constant(name):
    """json's NaN, Infinity and -Infinity are not JSON numbers: refused where they are read."""
    raise Refused("%s is not a number" % name)


def parse(text):
    """The checked command as a dict, or Refused saying what is wrong."""
    if isinstance(text, bytes):
        raise Refused("binary WebSocket messages are not accepted")
    if len(text) > MAX_MESSAGE:
        raise Refused("a message of %d bytes (at most %d)" % (len(text), MAX_MESSAGE))
    try:
        msg = json.loads(text, parse_constant=_no_constant)
    except ValueError as e:
        if isinstance(e, Refused):
            raise
        raise Refused("not JSON: %s" % e) from None
    except RecursionError:
        raise Refused("not JSON this server takes: nested too deeply") from None
    if not isinstance(msg, dict):
        raise Refused("a message must be a JSON object")
    kind = msg.get("type")
    if not isinstance(kind, str) or kind not in SCHEMA:
        raise Refused("unknown message type %r" % (kind if isinstance(kind, str) else type(kind).__name__)[:40])
    fields = SCHEMA[kind]
    extra = set(msg) - set(fields) - {"type"}
    if extra:
        raise Refused("%s: unexpected field %s" % (kind, sorted(extra)[0][:40]))
    out = {"type": kind}
    for name, spec in fields.items():
        if name not in msg:
            raise Refused("%s: missing %s" % (kind, name))
        v = msg[name]
        if spec[0] == "kind":
            if v not in BODY_KINDS:
                raise Refused("%s: kind must be one of %s" % (kind, ", ".join(BODY_KINDS)))
        else:
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise Refused("%s: %s must be a number" % (kind, name))
            if spec[0] == "int" and (not isinstance(v, int)):
                raise Refused("%s: %s must be a whole number" % (kind, name))
            if not math.isfinite(v) or v < spec[1] or v > spec[2]:
                raise Refused("%s: %s=%r is outside [%g, %g]" % (kind, name, v, spec[1], spec[2]))
        out[name] = v
    return out

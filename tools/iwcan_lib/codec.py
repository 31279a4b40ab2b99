# SPDX-License-Identifier: MIT
"""Every CAN frame iwsim sends or accepts, encoded and decoded through the DBC
(bridge/can/rnet_iwsim.dbc), and checked before anything acts on it: an unknown id, a wrong
length or a value outside its signal's range is a BadFrame of that kind."""
import pathlib

import can
import cantools

DBC = pathlib.Path(__file__).resolve().parents[2] / "bridge/can/rnet_iwsim.dbc"
HEARTBEAT = 0x8787878787878787  # eight bytes of 0x87


class BadFrame(ValueError):
    def __init__(self, kind, why):
        super().__init__(why)
        self.kind = kind


class Codec:
    def __init__(self, path=DBC):
        self.db = cantools.database.load_file(str(path))
        self.by_id = {m.frame_id: m for m in self.db.messages}

    def encode(self, name, timestamp=0.0, **values):
        m = self.db.get_message_by_name(name)
        data = m.encode(values, scaling=True, strict=True) if m.signals else b""
        return can.Message(arbitration_id=m.frame_id, is_extended_id=True, data=data,
                           timestamp=timestamp, is_rx=False)

    def decode(self, msg):
        """(name, values) of a frame that may be acted on; BadFrame otherwise."""
        if msg.is_error_frame:
            raise BadFrame("error_frame", "an error frame")
        if msg.is_remote_frame:
            raise BadFrame("remote_frame", "a remote frame")
        m = self.by_id.get(msg.arbitration_id) if msg.is_extended_id else None
        if m is None:
            raise BadFrame("unknown_id", "unknown id 0x%x" % msg.arbitration_id)
        if msg.dlc != m.length or len(msg.data) != m.length:
            raise BadFrame("wrong_length", "%s with %d bytes, not %d" % (m.name, len(msg.data), m.length))
        values = m.decode(bytes(msg.data), decode_choices=False, scaling=True) if m.signals else {}
        for s in m.signals:
            v = values[s.name]
            if (s.minimum is not None and v < s.minimum) or (s.maximum is not None and v > s.maximum):
                raise BadFrame("out_of_range", "%s %s=%s outside [%s, %s]" % (m.name, s.name, v, s.minimum, s.maximum))
        if m.name == "JsmHeartbeat" and values["Pattern"] != HEARTBEAT:
            raise BadFrame("out_of_range", "a heartbeat that is not eight bytes of 0x87")
        return m.name, values

# SPDX-License-Identifier: MIT
"""tools/iwproto.py against the shared vectors, and the framing's failure modes."""
import pathlib
import random
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import iwproto  # noqa: E402


def vectors():
    for line in (ROOT / "tests/data/protocol_vectors.txt").read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        name, mtype, seq, fields, frame = (c.strip() for c in line.split("|"))
        msg = iwproto.parse_vector_fields(int(mtype), fields)
        msg.sequence = int(seq)
        yield name, msg, bytes.fromhex(frame)


def test_crc_check_value():
    assert iwproto.crc16(b"123456789") == 0x29B1


def test_every_vector_encodes_and_decodes():
    names = []
    for name, msg, frame in vectors():
        assert iwproto.encode(msg) == frame, name
        assert iwproto.decode_frame(frame[:-1]) == msg, name
        names.append(name)
    assert len(names) == 9


def test_stream_resynchronises_after_garbage_split_and_merged_frames():
    frames = [f for _, _, f in vectors()]
    rnd = random.Random(4)
    stream = b"\x13\x37garbage" + frames[0] + b"".join(frames[1:4]) + b"\xff\xfe" * 3 + b"\x00" + frames[4]
    bad = bytearray(frames[5])
    bad[3] ^= 0x40  # a flipped bit: CRC error
    stream += bytes(bad) + b"\x01" * 200 + b"\x00" + frames[6]
    dec, got, at = iwproto.Decoder(), [], 0
    while at < len(stream):  # arbitrary splits
        n = rnd.randint(1, 7)
        got += dec.feed(stream[at:at + n])
        at += n
    expected = [m for _, m, _ in vectors()]
    # Frame 0 follows garbage with no delimiter between: it is lost with it (resynchronisation
    # happens at the next 0x00). Frame 5 has a flipped bit. The 200-byte run is oversize.
    assert got == [expected[i] for i in (1, 2, 3, 4, 6)]
    assert dec.counters["oversize"] == 1 and dec.counters["errors"] == 3
    assert dec.counters["frames"] == 5


def test_the_module_docstring_example_runs():
    import doctest
    result = doctest.testmod(iwproto)
    assert result.attempted >= 2 and result.failed == 0

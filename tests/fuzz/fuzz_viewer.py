# SPDX-License-Identifier: MIT
"""The viewer's decoders under atheris (coverage-guided, libFuzzer's engine): the server's
datagrams (status.py), the pages' messages (commands.py), STL files (models.check_stl) and run
logs (replay.load_csv). Each must answer with its own error (BadMessage, Refused, BadModel,
ReplayError) or a result; any other exception is a bug and stops the run with the input.

    .venv/bin/python tests/fuzz/fuzz_viewer.py -runs=100000 [CORPUS_DIR]   (CTest: fuzz_viewer)"""
import os
import sys
import tempfile

import atheris

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
with atheris.instrument_imports():
    from viewer_lib import commands, models, replay, status

SCRATCH = tempfile.mkdtemp(prefix="fuzz_viewer_")
FILE = os.path.join(SCRATCH, "input")


def server_datagram(data):
    try:
        root = status.parse_xml(data, "fuzz")
        {"Lab": status.lab, "Grid": status.grid, "Robot": status.robot}.get(root.tag, lambda r: None)(root)
    except status.BadMessage:
        pass


def page_message(data):
    try:
        c = commands.parse(data.decode("utf-8", errors="replace"))
        assert c["type"] in commands.SCHEMA
    except commands.Refused:
        pass


def stl(data):
    with open(FILE, "wb") as f:
        f.write(data)
    try:
        assert models.check_stl(FILE) >= 1
    except models.BadModel:
        pass


def run_log(data):
    with open(FILE, "wb") as f:
        f.write(b"t,robot,x,y,dir_deg,v,s0_value,s0_distance\n" + data)
    try:
        frames = replay.load_csv(FILE)["frames"]
        assert frames and all(a[0] <= b[0] for a, b in zip(frames, frames[1:]))
    except replay.ReplayError:
        pass


TARGETS = [server_datagram, page_message, stl, run_log]


def one(data):
    if not data:
        return
    TARGETS[data[0] % len(TARGETS)](data[1:])


if __name__ == "__main__":
    atheris.Setup(sys.argv, one)
    atheris.Fuzz()

# SPDX-License-Identifier: MIT
"""The project's version for the Python tools' --version: the one CMakeLists.txt declares (one
place for it). Standard library only, so the agents can use it with any python3."""
import pathlib
import re

_CMAKE = pathlib.Path(__file__).resolve().parent.parent / "CMakeLists.txt"


def version():
    try:
        m = re.search(r"project\(iwsim VERSION ([0-9.]+)", _CMAKE.read_text())
        return m.group(1) if m else "unknown"
    except OSError:
        return "unknown"


def add_version(parser, prog):
    """Gives an argparse parser `--version` ("PROG VERSION", exit 0)."""
    parser.add_argument("--version", action="version", version=f"{prog} {version()}")

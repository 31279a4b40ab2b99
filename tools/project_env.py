# SPDX-License-Identifier: MIT
"""Runs a tool with the project's environment whatever python3 comes first on PATH: a tool that
imports this module first is started again with the project venv's interpreter (tools/setup makes
.venv) when another one started it."""
import os
import pathlib
import sys

VENV = pathlib.Path(__file__).resolve().parent.parent / ".venv"


def use_venv():
    python = VENV / "bin" / "python"
    if pathlib.Path(sys.prefix).resolve() == VENV.resolve():
        return
    if not python.exists():
        sys.exit("%s: no project venv at %s: run tools/setup first" % (sys.argv[0], VENV))
    os.execv(str(python), [str(python)] + sys.argv)


use_venv()

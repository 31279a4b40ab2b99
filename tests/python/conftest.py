# SPDX-License-Identifier: MIT
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def iwsim():
    exe = os.environ.get("IWSIM")
    assert exe and os.access(exe, os.X_OK), "set IWSIM to the built iwsim command"

    def run(*args, stdin=None, check=None):
        p = subprocess.run([exe, *map(str, args)], input=stdin, capture_output=True, text=True,
                           timeout=120)
        if check is not None:
            assert p.returncode == check, p.stderr
        return p

    return run


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(autouse=True)
def no_process_outlives_its_test():
    """Whatever a test started through iwsimd_harness.spawn and left running is stopped."""
    yield
    import iwsimd_harness
    iwsimd_harness.stop_leftovers()

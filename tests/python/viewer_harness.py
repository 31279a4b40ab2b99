# SPDX-License-Identifier: MIT
"""What the viewer tests share: iwsimd on a scenario or a lab, tools/viewer on a free port, a
headless Debian Chromium driven by Playwright (its own browser download cannot work here; WebGL
through SwiftShader), console errors collected, screenshots written as test artefacts."""
import os
import pathlib
import re
import sys

import iwsimd_harness

ROOT = pathlib.Path(__file__).resolve().parents[2]
VIEWER = ROOT / "tools" / "viewer.py"
PYTHON = sys.executable
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--no-first-run", "--disable-quic"]
# WebGL through SwiftShader warns about its own speed; that is not the page's fault.
BENIGN_CONSOLE = re.compile(r"GPU stall due to ReadPixels|GL Driver Message|Automatic fallback to software WebGL")


def artefacts():
    d = pathlib.Path(os.environ.get("IWSIM_TEST_ARTEFACTS", ROOT / "build" / "tests" / "artefacts")) / "viewer"
    d.mkdir(parents=True, exist_ok=True)
    return d


def iwsimd(*args):
    """iwsimd on a free port; returns (process, (host, port))."""
    port = iwsimd_harness.free_port()
    p = iwsimd_harness.spawn([os.environ["IWSIMD"], "--port", port, *args])
    line = p.stderr.readline()
    while line.startswith("t="):  # a scenario's firmware speaks first
        line = p.stderr.readline()
    assert "listening on 127.0.0.1:%d" % port in line, line
    return p, ("127.0.0.1", port)


def viewer(*args):
    """tools/viewer on a free port; returns (process, url)."""
    p = iwsimd_harness.spawn([PYTHON, VIEWER, "--http", "127.0.0.1:0", "--iwsim", os.environ["IWSIM"], *args])
    line = p.stdout.readline()
    m = re.match(r"tools/viewer: (http://127\.0\.0\.1:\d+/)", line)
    assert m, line + p.stderr.read()
    return p, m.group(1)


class Page:
    """A page with its console errors collected (anything not benign fails the test at close)."""

    def __init__(self, browser, url, size=(1280, 720), init_script=None):
        self.errors = []
        self.page = browser.new_page(viewport={"width": size[0], "height": size[1]})
        if init_script:
            self.page.add_init_script(init_script)
        self.page.on("console", lambda m: m.type == "error" and not BENIGN_CONSOLE.search(m.text)
                     and self.errors.append(m.text))
        self.page.on("pageerror", lambda e: self.errors.append("page error: %s" % e))
        self.page.goto(url)
        self.page.wait_for_function("window.iwsimViewer !== undefined")

    def js(self, expr, arg=None):
        return self.page.evaluate(expr, arg)

    def wait(self, expr, timeout=20000):
        self.page.wait_for_function(expr, timeout=timeout)

    def shot(self, name):
        path = artefacts() / name
        self.page.screenshot(path=str(path))
        return path

    def close(self):
        errors = list(self.errors)
        self.page.close()
        assert not errors, "console errors: %s" % errors

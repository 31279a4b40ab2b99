# SPDX-License-Identifier: MIT
"""tools/log2mcap: a recorded run as MCAP with Foxglove's schemas (viewer_lib/mcap_export.py).

    tools/log2mcap --scenario SCENARIO.xml LOG OUT.mcap
LOG: an `iwsim run --log` CSV or an iwbridge LCM capture. Exit 0 written, 2 bad input."""
import argparse
import os
import sys
import warnings

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import project_env  # noqa: F401,E402  (first: the project's venv, whatever python3 started this)
from iwversion import add_version  # noqa: E402
from viewer_lib import replay  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def main(argv=None):
    ap = argparse.ArgumentParser(prog="tools/log2mcap", description="A recorded run as MCAP (Foxglove schemas).")
    ap.add_argument("log", help="an `iwsim run --log` CSV or an iwbridge LCM capture")
    ap.add_argument("out", help="the MCAP file to write (replaced)")
    ap.add_argument("--scenario", required=True, help="the run's scenario (the map, checkpoints, bodies)")
    ap.add_argument("--iwsim", default=os.environ.get("IWSIM", os.path.join(os.path.dirname(HERE), "build", "bin", "iwsim")))
    add_version(ap, "tools/log2mcap")
    a = ap.parse_args(argv)
    try:
        data = replay.load(a.log, a.scenario, a.iwsim)
    except replay.ReplayError as e:
        print("tools/log2mcap: %s" % e, file=sys.stderr)
        return 2
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        from viewer_lib import mcap_export
        try:
            n = mcap_export.write(data, a.out)
        except OSError as e:
            print("tools/log2mcap: %s: %s" % (a.out, e), file=sys.stderr)
            return 2
    print("tools/log2mcap: %s: %d messages, %d steps" % (a.out, n, len(data["frames"])))
    return 0


if __name__ == "__main__":
    sys.exit(main())

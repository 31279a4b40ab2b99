# SPDX-License-Identifier: MIT
"""tools/campaign's parts: the SPEC (spec.py), the variants it describes (variants.py), their
scenario files (scenarios.py), running them on Ray (runner.py), and the table, summary and plots
(report.py)."""

# SPDX-License-Identifier: MIT
"""tools/iwcan's parts: the DBC codec (codec.py), the boards' protocol relay (relay.py) and the
power-module gateway (gateway.py)."""

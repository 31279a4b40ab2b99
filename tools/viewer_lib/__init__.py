# SPDX-License-Identifier: MIT
"""tools/viewer's parts: the link to iwsimd, the page's server, replay, manual driving, models."""

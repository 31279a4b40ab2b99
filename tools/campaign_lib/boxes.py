# SPDX-License-Identifier: MIT
"""Boxes added at random to a course (a SPEC's [boxes] table): `count` boxes of sides within
`size`, standing in the band `band` (y, m) between the course's first and last checkpoint (the
course runs along x), kept `clear_start` and `clear_end` m from them along the way driven, not
overlapping each other, and leaving at every x a gap across the band at least `min_gap` m wide
(or `gap_over_chair` m wider than the chair's width across, its Height). Drawn by rejection from
the run's own stream, so a run's boxes depend on the campaign seed and its index only.

    [boxes]
    count = [2, 3]
    size = {min = 0.3, max = 0.8}
    band = {min = 5.1304, max = 6.91}
    clear_start = 1.2
    clear_end = 0.8
    gap_over_chair = 0.2
    replace_obstacles = true     # the base scenario's own obstacles are taken out
"""
MAX_TRIES = 2_000  # with at most 16 boxes: a run's draw is bounded work, whatever the SPEC


class BoxError(ValueError):
    pass


def _largest_gap(intervals, lo, hi):
    """The widest free stretch of [lo, hi] outside the (y0, y1) intervals."""
    best, at = 0.0, lo
    for y0, y1 in sorted(intervals):
        best = max(best, y0 - at)
        at = max(at, y1)
    return max(best, hi - at)


def gaps_ok(boxes, band, min_gap):
    """At every x a box covers, the band keeps a free stretch of min_gap: checked at each box
    edge (the free stretches change only there) and between edges."""
    xs = sorted({b[0] for b in boxes} | {b[2] for b in boxes})
    probes = xs + [(a + b) / 2 for a, b in zip(xs, xs[1:])]
    for x in probes:
        covering = [(b[1], b[3]) for b in boxes if b[0] <= x <= b[2]]
        if covering and _largest_gap(covering, band[0], band[1]) < min_gap:
            return False
    return True


def draw(spec, stream, x_start, x_end, chair_width):
    """[(x0, y0, x1, y1)] for one run. x_start/x_end: the first and last checkpoint's x."""
    forward = x_end >= x_start
    lo = min(x_start, x_end) + (spec["clear_start"] if forward else spec["clear_end"])
    hi = max(x_start, x_end) - (spec["clear_end"] if forward else spec["clear_start"])
    band = (spec["band"]["min"], spec["band"]["max"])
    min_gap = spec["min_gap"] if "min_gap" in spec else chair_width + spec["gap_over_chair"]
    counts = spec["count"]
    n = counts[stream.next() % len(counts)]
    smin, smax = spec["size"]["min"], spec["size"]["max"]
    for _ in range(MAX_TRIES):
        boxes = []
        for _ in range(n):
            w = smin + (smax - smin) * stream.uniform()
            h = smin + (smax - smin) * stream.uniform()
            if hi - lo < w or band[1] - band[0] < h:
                raise BoxError(f"a {w:.2f} x {h:.2f} m box does not fit between x {lo:.2f} and {hi:.2f} "
                               f"in the band {band[0]}-{band[1]}")
            x0 = lo + (hi - lo - w) * stream.uniform()
            y0 = band[0] + (band[1] - band[0] - h) * stream.uniform()
            boxes.append((x0, y0, x0 + w, y0 + h))
        overlap = any(a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]
                      for i, a in enumerate(boxes) for b in boxes[i + 1:])
        if not overlap and gaps_ok(boxes, band, min_gap):
            return boxes
    raise BoxError(f"no {n} boxes left a {min_gap:.2f} m gap in {MAX_TRIES} tries: widen the band or "
                   "shrink the boxes")

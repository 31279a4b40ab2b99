# SPDX-License-Identifier: MIT
"""Boxes added at random to a course (a SPEC's [boxes] table): `count` boxes of sides within
`size`, standing in the band `band` (y, m) between the course's first and last checkpoint (the
course runs along x), kept `clear_start` and `clear_end` m from them along the way driven, not
overlapping each other, and leaving a way through whose every gap is at least `min_gap` m wide
(or `gap_over_chair` m wider than the chair's width across, its Height): no chain of boxes, each
nearer the next than that, joins one side of the band to the other. (So a gap between two boxes
counts as well as a gap between a box and a wall: two boxes set one above the other a little
apart along x leave a wide stretch at every x, but the chair must pass diagonally between them.)
Drawn by rejection from the run's own stream, so a run's boxes depend on the campaign seed and
its index only.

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


def _distance(a, b):
    """The least distance between two boxes (x0, y0, x1, y1), 0 where they meet."""
    dx = max(0.0, b[0] - a[2], a[0] - b[2])
    dy = max(0.0, b[1] - a[3], a[1] - b[3])
    return (dx * dx + dy * dy) ** 0.5


def passage(boxes, band):
    """m: the widest disc that can pass along the band between the boxes, the course's passage
    width: the least, over the chains of obstacles (the band's two sides and the boxes) that join
    one side to the other, of the chain's widest gap (found by joining the nearest pairs first)."""
    n = len(boxes)
    low, high = n, n + 1  # the band's sides
    pairs = [(band[1] - band[0], low, high)]
    for i, a in enumerate(boxes):
        pairs += [(a[1] - band[0], i, low), (band[1] - a[3], i, high)]
        pairs += [(_distance(a, boxes[j]), i, j) for j in range(i + 1, n)]
    parent = list(range(n + 2))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for gap, i, j in sorted(pairs):
        parent[root(i)] = root(j)
        if root(low) == root(high):
            return max(0.0, gap)
    return band[1] - band[0]  # not reached: the sides' own pair joins them


def gaps_ok(boxes, band, min_gap):
    """Whether every gap on the way through is at least min_gap wide: no chain of obstacles, each
    less than min_gap from the next, joins the band's sides."""
    return passage(boxes, band) >= min_gap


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

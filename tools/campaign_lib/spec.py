# SPDX-License-Identifier: MIT
"""A campaign SPEC (TOML, or YAML with the same tables as mappings): a base scenario and what
varies. Every size and number is bounded and
checked here; a bad SPEC is refused with what is wrong and where.

    [campaign]
    base = "../scenarios/liacc_slalom.xml"   # relative to the SPEC
    seed = 1                                 # the campaign seed: run i's seed derives from it
    runs = 1000                              # "random": this many samples
    mode = "random"                          # or "grid": every combination of the `values`
    robot = 1                                # the robot the chair.* and start.* keys change

    [vary]                                   # each: {min, max} (random) or {values = [...]}
    "obstacle.1.dx" = {min = -0.3, max = 0.3}   # m: obstacle 1 (file order, from 1) moved
    "obstacle.1.dy" = {min = -0.1, max = 0.1}
    "obstacle.2.scale" = {min = 0.8, max = 1.2} # resized about its centre
    "start.dir_deg" = {min = -15, max = 15}     # the start heading turned
    "course.shift" = {min = -3, max = 8}        # m: obstacles, checkpoints, start, waypoints along x
    "course.reverse" = {values = [0, 1]}        # 1: driven the other way (checkpoints, route, start)
    "noise.scale" = {min = 0.5, max = 2}        # the scenario's NoiseScale (every noise deviation)
    "chair.MaxSpeed" = {values = [0.4, 0.5]}    # any numeric <Robot> attribute
    "param.speed" = {min = 0.4, max = 0.7}      # a firmware <Param>
    "fault" = {values = ["", "kind=dropout,robot=1,channel=0,from=20,to=30"]}   # a <Fault>, or none

    [boxes]                                  # optional: boxes added at random (campaign_lib/boxes.py)
"""
import math
import pathlib
import re
import tomllib

MAX_RUNS = 10_000_000
MAX_KEYS = 64
MAX_VALUES = 10_000
KEY = re.compile(r"^(obstacle\.[1-9][0-9]{0,3}\.(dx|dy|scale)|start\.(dx|dy|dir_deg)|course\.(shift|reverse)|noise\.scale|"
                 r"chair\.[A-Za-z]{1,40}|param\.[A-Za-z_][A-Za-z0-9_]{0,63}|fault)$")


class SpecError(ValueError):
    pass


def _parse(path, raw):
    """The document as a dict: TOML, or YAML for a .yaml/.yml file (no anchors or aliases, which
    could make a small file expand without bound)."""
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SpecError(f"{path}: {e}") from None
    if path.suffix.lower() not in (".yaml", ".yml"):
        try:
            return tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise SpecError(f"{path}: {e}") from None
        except RecursionError:
            raise SpecError(f"{path}: nested too deeply") from None
    import yaml
    try:
        for event in yaml.parse(text, Loader=yaml.SafeLoader):
            if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None):
                m = event.start_mark
                raise SpecError(f"{path}:{m.line + 1}:{m.column + 1}: anchors and aliases are not accepted")
        doc = yaml.safe_load(text)
    except RecursionError:
        raise SpecError(f"{path}: nested too deeply") from None
    except yaml.YAMLError as e:
        m = getattr(e, "problem_mark", None)
        where = f"{path}:{m.line + 1}:{m.column + 1}" if m else str(path)
        raise SpecError(f"{where}: {getattr(e, 'problem', None) or e}") from None
    if not isinstance(doc, dict):
        raise SpecError(f"{path}: the document must be a mapping of tables")
    return doc


def _number(where, v):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or abs(v) > 1e6:
        raise SpecError(f"{where}: {v!r} is not a finite number within 1e6")
    return float(v)


def load(path):
    """The SPEC as a dict: base (absolute path), seed, runs, mode, robot, vary {key: spec}."""
    path = pathlib.Path(path)
    try:
        raw = path.read_bytes()
    except OSError as e:
        raise SpecError(f"{path}: cannot read: {e.strerror}") from None
    if len(raw) > 1 << 20:
        raise SpecError(f"{path}: {len(raw)} bytes, over 1 MiB")
    doc = _parse(path, raw)
    c = doc.get("campaign")
    if not isinstance(c, dict):
        raise SpecError(f"{path}: no [campaign] table")
    unknown = set(doc) - {"campaign", "vary", "boxes"}
    if unknown:
        raise SpecError(f"{path}: unknown table(s) {sorted(unknown)}")
    if not isinstance(c.get("base"), str):
        raise SpecError(f"{path}: [campaign] base must name the base scenario")
    base = (path.parent / c["base"]).resolve()
    if not base.is_file():
        raise SpecError(f"{path}: [campaign] base {c['base']}: no such file")
    mode = c.get("mode", "random")
    if mode not in ("random", "grid"):
        raise SpecError(f"{path}: [campaign] mode {mode!r} is not random or grid")
    seed = c.get("seed", 1)
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**63:
        raise SpecError(f"{path}: [campaign] seed must be a whole number in [0, 2^63)")
    robot = c.get("robot", 1)
    if isinstance(robot, bool) or not isinstance(robot, int) or not 1 <= robot <= 1048576:
        raise SpecError(f"{path}: [campaign] robot must be a robot id")
    vary = doc.get("vary", {})
    if not isinstance(vary, dict) or len(vary) > MAX_KEYS:
        raise SpecError(f"{path}: [vary] must be a table of at most {MAX_KEYS} keys")
    out = {}
    for key, v in vary.items():
        where = f"{path}: [vary] {key}"
        if not KEY.match(key):
            raise SpecError(f"{where}: not a key this tool varies (obstacle.N.dx|dy|scale, start.dx|dy|dir_deg, "
                            "course.shift|reverse, noise.scale, chair.ATTRIBUTE, param.NAME, fault)")
        if not isinstance(v, dict) or not (set(v) <= {"min", "max", "values"}) or \
                (("values" in v) == ("min" in v or "max" in v)):
            raise SpecError(f"{where}: give either min and max, or values")
        if "values" in v:
            vals = v["values"]
            if not isinstance(vals, list) or not 1 <= len(vals) <= MAX_VALUES:
                raise SpecError(f"{where}: values must be a list of 1 to {MAX_VALUES}")
            if key == "fault":
                if not all(isinstance(x, str) and len(x) <= 512 for x in vals):
                    raise SpecError(f"{where}: fault values are --fault specs (strings), or \"\" for none")
                out[key] = {"values": vals}
            else:
                out[key] = {"values": [_number(where, x) for x in vals]}
        else:
            if key == "fault" or "min" not in v or "max" not in v:
                raise SpecError(f"{where}: a range needs min and max (fault takes values)")
            lo, hi = _number(where, v["min"]), _number(where, v["max"])
            if not lo <= hi:
                raise SpecError(f"{where}: min {lo} is above max {hi}")
            if mode == "grid":
                raise SpecError(f"{where}: a grid needs values, not a range")
            out[key] = {"min": lo, "max": hi}
    runs = c.get("runs")
    if mode == "grid":
        runs = 1
        for v in out.values():
            runs *= len(v["values"])
    if isinstance(runs, bool) or not isinstance(runs, int) or not 1 <= runs <= MAX_RUNS:
        raise SpecError(f"{path}: [campaign] runs must be a whole number in [1, {MAX_RUNS}]"
                        + (" (the grid's combinations)" if mode == "grid" else ""))
    if "course.reverse" in out and not set(out["course.reverse"].get("values", [2])) <= {0, 1}:
        raise SpecError(f"{path}: [vary] course.reverse: values must be 0 (as given) or 1 (reversed)")
    boxes = _boxes(path, doc["boxes"]) if "boxes" in doc else None
    return {"path": str(path.resolve()), "base": str(base), "seed": seed, "runs": runs, "mode": mode,
            "robot": robot, "vary": out, "boxes": boxes}


def _range(where, v, lo, hi):
    if not isinstance(v, dict) or set(v) != {"min", "max"}:
        raise SpecError(f"{where}: must be {{min = .., max = ..}}")
    a, b = _number(where, v["min"]), _number(where, v["max"])
    if not lo <= a <= b <= hi:
        raise SpecError(f"{where}: needs {lo} <= min <= max <= {hi}")
    return {"min": a, "max": b}


def _boxes(path, b):
    where = f"{path}: [boxes]"
    if not isinstance(b, dict):
        raise SpecError(f"{where} must be a table")
    known = {"count", "size", "band", "clear_start", "clear_end", "min_gap", "gap_over_chair",
             "replace_obstacles", "height"}
    if set(b) - known:
        raise SpecError(f"{where}: unknown key(s) {sorted(set(b) - known)}")
    count = b.get("count")
    if not isinstance(count, list) or not 1 <= len(count) <= 64 or \
            not all(isinstance(c, int) and not isinstance(c, bool) and 1 <= c <= 16 for c in count):
        raise SpecError(f"{where} count: a list of box counts, each 1 to 16")
    if ("min_gap" in b) == ("gap_over_chair" in b):
        raise SpecError(f"{where}: give min_gap (m) or gap_over_chair (m over the chair's width), one of them")
    out = {"count": count, "size": _range(f"{where} size", b.get("size"), 0.01, 100),
           "band": _range(f"{where} band", b.get("band"), -1e6, 1e6),
           "replace_obstacles": bool(b.get("replace_obstacles", False))}
    for key, default in (("clear_start", 1.0), ("clear_end", 1.0), ("height", 1.0)):
        out[key] = _number(f"{where} {key}", b.get(key, default))
        if not 0 <= out[key] <= 1000:
            raise SpecError(f"{where} {key}: must be in [0, 1000] m")
    for key in ("min_gap", "gap_over_chair"):
        if key in b:
            out[key] = _number(f"{where} {key}", b[key])
            if not -100 <= out[key] <= 100:
                raise SpecError(f"{where} {key}: must be within 100 m")
    if not isinstance(b.get("replace_obstacles", False), bool):
        raise SpecError(f"{where} replace_obstacles: true or false")
    return out

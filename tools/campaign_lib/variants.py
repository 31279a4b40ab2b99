# SPDX-License-Identifier: MIT
"""Run i of a campaign: its seed and its varied values, from the campaign seed and i alone (so a
run can be made again by itself, and any number of workers gives the same table). SplitMix64, the
same generator the simulation seeds its streams with (iwsim/rng.h), written out here so the values
do not depend on Python's random module."""

MASK = (1 << 64) - 1


def splitmix64(x):
    """(next state, value)."""
    x = (x + 0x9E3779B97F4A7C15) & MASK
    z = x
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return x, z ^ (z >> 31)


class Stream:
    def __init__(self, seed, index):
        self.x = (seed ^ (index * 0xD1B54A32D192ED03)) & MASK

    def next(self):
        self.x, v = splitmix64(self.x)
        return v

    def uniform(self):  # [0, 1), 53 bits
        return (self.next() >> 11) * (1.0 / 9007199254740992.0)


def run(spec, i):
    """{'seed': int, 'values': {key: value}} of run i (0-based)."""
    s = Stream(spec["seed"], i)
    seed = s.next() >> 11  # a whole number that a scenario's Seed holds exactly (< 2^53)
    values = {}
    keys = sorted(spec["vary"])  # a fixed order: the SPEC's key order does not change the draws
    if spec["mode"] == "grid":
        rest = i
        for key in reversed(keys):  # the last key varies fastest
            vals = spec["vary"][key]["values"]
            values[key] = vals[rest % len(vals)]
            rest //= len(vals)
    else:
        for key in keys:
            v = spec["vary"][key]
            if "values" in v:
                values[key] = v["values"][s.next() % len(v["values"])]
            else:
                values[key] = v["min"] + (v["max"] - v["min"]) * s.uniform()
    return {"seed": seed, "values": {k: values[k] for k in keys}}


def box_stream(spec, i):
    """Run i's stream for its random boxes: apart from its varied values' stream, so adding
    [boxes] to a SPEC does not change the other draws."""
    return Stream(spec["seed"] ^ 0xB0C5B0C5B0C5B0C5, i)

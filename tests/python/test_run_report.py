# SPDX-License-Identifier: MIT
"""What iwsim run reports besides passing: each robot's minimum clearance to walls, obstacles and
the lab's limits (against distances worked out by hand), and the scenario's NoiseScale (0 is the
noise-free run, 1 the default, and a larger scale changes the run)."""
import json

LAB = """<Lab Name="box" Width="10" Height="10">
  <Wall Height="1"><Corner X="5" Y="4"/><Corner X="6" Y="4"/><Corner X="6" Y="6"/><Corner X="5" Y="6"/></Wall>
</Lab>
"""


def still_robot(tmp_path, x, y, dir_deg, extra=""):
    """A chair with no firmware (it never moves): Width 1 along its heading, Height 0.6, COM 0.5."""
    (tmp_path / "box.xml").write_text(LAB)
    p = tmp_path / f"still_{x}_{y}_{dir_deg}.xml"
    p.write_text(f"""<Scenario Name="still" Map="box.xml" TimeLimit="1" {extra}>
  <Obstacle X0="1" Y0="8" X1="2" Y1="9.5"/>
  <Robot Name="C" Id="1" Width="1" Height="0.6" COM="0.5" X="{x}" Y="{y}" DIR="{dir_deg}"/>
</Scenario>
""")
    return p


def clearance(iwsim, path):
    out = json.loads(iwsim("run", path, "--json", "--quiet").stdout)
    return out["robots"][0]["min_clearance"]


def test_minimum_clearance_is_the_distance_to_the_nearest_wall_obstacle_or_limit(iwsim, tmp_path):
    # Facing the wall: the front edge at x 3.5, the wall's face at x 5.
    assert abs(clearance(iwsim, still_robot(tmp_path, 3, 5, 0)) - 1.5) < 1e-9
    # Turned 90 degrees: the body spans x 2.7-3.3, so 1.7 to the wall; the lab's limits are farther.
    assert abs(clearance(iwsim, still_robot(tmp_path, 3, 5, 90)) - 1.7) < 1e-9
    # Near the lab's bottom limit: the body's lower side at y 0.7 (the wall's corner is farther).
    assert abs(clearance(iwsim, still_robot(tmp_path, 8, 1, 0)) - 0.7) < 1e-9
    # Diagonally off the wall's corner (5, 6): the body's corner (4.5, 6.7) is 0.5 and 0.7 away.
    got = clearance(iwsim, still_robot(tmp_path, 4, 7, 0))
    assert abs(got - (0.5 ** 2 + 0.7 ** 2) ** 0.5) < 1e-9, got
    # Below the scenario's obstacle (x 1-2, y 8-9.5): the top side at y 7.3, 0.7 under it.
    assert abs(clearance(iwsim, still_robot(tmp_path, 1.5, 7, 0)) - 0.7) < 1e-9


def run_hash(iwsim, path, *extra):
    return json.loads(iwsim("run", path, "--json", "--quiet", *extra).stdout)["hash"]


def test_noise_scale_zero_is_the_noise_free_run_and_one_is_the_default(iwsim, root, tmp_path):
    base = (root / "maps/scenarios/liacc_slalom.xml").read_text().replace(
        'Map="../IW_LIACC.xml"', f'Map="{root}/maps/IW_LIACC.xml"')

    def scaled(k):
        p = tmp_path / f"scale_{k}.xml"
        p.write_text(base.replace('Noise="On"', f'Noise="On" NoiseScale="{k}"'))
        return p
    default = run_hash(iwsim, root / "maps/scenarios/liacc_slalom.xml")
    assert run_hash(iwsim, scaled(1)) == default
    assert run_hash(iwsim, scaled(0)) == run_hash(iwsim, root / "maps/scenarios/liacc_slalom.xml", "--no-noise")
    assert run_hash(iwsim, scaled(0)) != default
    assert run_hash(iwsim, scaled(3)) not in (default, run_hash(iwsim, scaled(0)))
    bad = iwsim("run", scaled(-1), "--json", check=2)
    assert "scale_-1.xml:4:" in bad.stderr and "NoiseScale" in bad.stderr

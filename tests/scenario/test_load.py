"""The strict loader: every bad input gets one line naming file, key, value and what is allowed."""

from __future__ import annotations

from pathlib import Path

import pytest

from swarm_mj import ScenarioError, load_scenario, parse_scenario
from swarm_mj.cli.commands import main

ROOT = Path(__file__).resolve().parents[2]
GOOD = (ROOT / "scenarios" / "narrow_space.yaml").read_text()

# (YAML text, pattern the message must match)
BAD = [
    ("robots: {count: 0}", r"bad\.yaml:\d+: robots\.count: 0 must be a positive"),
    ("robots: {count: 2.5}", r"robots\.count: 2\.5 is not an integer"),
    ("robots: {cuont: 3}", r"robots\.cuont: unknown key; did you mean 'count'\?"),
    ("robots: {radius: -0.1}", r"robots\.radius: -0\.1 must be a positive"),
    ("robots: {mass: .nan}", r"robots\.mass: NaN is not allowed"),
    ("robots: {force_limit: .inf}", r"robots\.force_limit: inf must be a positive finite"),
    ("robots: [1, 2]", r"robots: expected a mapping of keys, got a list"),
    ("robots: {count: yes}", r"robots\.count: True is not an integer"),
    ("robtos: {}", r"robtos: unknown key; did you mean 'robots'\?"),
    ("simulation: {timestep: 0.0}", r"simulation\.timestep: 0\.0 must be a positive"),
    ("simulation: {timestep: 0.02, control_period: 0.01}",
     r"simulation\.timestep: 0\.02 must not exceed control_period"),
    ("simulation: {timestep: 0.003, control_period: 0.01}",
     r"simulation\.control_period: 0\.01 must be a whole multiple of timestep"),
    ("simulation: {dynamics: soft}", r"simulation\.dynamics: 'soft' is not allowed; use one of 'contact', 'ideal'"),
    ("simulation: {solver: fast}", r"simulation\.solver: 'fast' is not allowed"),
    ("regions: []", r"regions: needs at least one region"),
    ("regions: [{start: 1.0, shape: circle, radius: 5}]", r"regions\[0\]\.start: 1\.0: the first region must start at 0"),
    ("regions: [{shape: square, radius: 5}]", r"regions\[0\]\.shape: 'square' is not allowed"),
    ("regions: [{shape: circle}]", r"regions\[0\]\.radius: 0\.0 must be > 0 for a circle"),
    ("regions: [{shape: ring, inner: 5, outer: 4}]", r"regions\[0\]\.inner: 5\.0 must satisfy 0 < inner < outer"),
    ("regions: [{shape: ellipse, radii: [3]}]", r"regions\[0\]\.radii: \[3\] must be a list of 2 values"),
    ("regions: [{shape: circle, radius: 0.5}]", r"regions\[0\]\.shape: region of .* cannot hold 100 robots"),
    ("regions: [{shape: circle, radius: 10}, {start: 99, shape: circle, radius: 9}]",
     r"regions\[1\]\.start: 99\.0 is after the end of the run"),
    ("initial: {size: [5.0, 5.0]}", r"initial\.size: \[5\.0, 5\.0\] m is too small for 100 robots"),
    ("initial: {speed_max: -1}", r"initial\.speed_max: -1\.0 must be a finite number >= 0"),
    ("reference: {velocity: [1, .inf]}", r"reference\.velocity\[1\]: inf must be finite"),
    ("controller: {k_v: -1}", r"controller\.k_v: -1\.0 must be a finite number >= 0"),
    ("controller: {kv: 1}", r"controller\.kv: unknown key; did you mean 'k_v'\?"),
    ("controller: {objective_scale: metres}", r"controller\.objective_scale: 'metres' is not allowed"),
    ("controller: {detection_range: 0}", r"controller\.detection_range: 0\.0 must be a positive"),
    ("plant: {dynamics: {model: cubic}}", r"plant\.dynamics\.model: 'cubic' is unknown; use one of"),
    ("plant: {dynamics: {model: paper, params: {c_q: 1.0}}}", r"plant\.dynamics\.params\.c_q: unknown parameter"),
    ("walls: [{center: [0, 0], size: [2, 2]}]", r"walls\[0\]\.center: \[0\.0, 0\.0\]: the wall overlaps the start area"),
    ("expect: ['inside >= 0.9']", r"expect\[0\]: 'inside' is not a metric"),
    ("expect: ['inside_fraction about 0.9']", r"expect\[0\]: 'inside_fraction about 0\.9' is not a check"),
    ("expect: ['inside_fraction >= 0.9 at t=500']", r"expect\[0\]: .* is after the end of the run"),
    ("seed: [1]", r"seed: \[1\] is not an integer"),
    ("robots: {count: 3\n  radius: 1}", r"bad\.yaml:\d+: not valid YAML"),
    ("- a\n- b", r"bad\.yaml: expected a YAML mapping of sections, got a list"),
    ("", r"bad\.yaml: the file is empty"),
]


@pytest.mark.parametrize("text, pattern", BAD, ids=[b[0][:40] for b in BAD])
def test_bad_scenario_gives_one_line_error(text, pattern):
    with pytest.raises(ScenarioError, match=pattern) as info:
        parse_scenario(text, "bad.yaml")
    assert "\n" not in str(info.value)


def test_error_names_the_line_of_the_key():
    text = GOOD.replace("radius: 0.2 ", "radius: -0.2 ")
    with pytest.raises(ScenarioError) as info:
        parse_scenario(text, "ns.yaml")
    line = next(k + 1 for k, row in enumerate(text.splitlines()) if "radius: -0.2" in row)
    assert str(info.value).startswith(f"ns.yaml:{line}: robots.radius:")


def test_files_that_are_not_scenarios(tmp_path):
    with pytest.raises(ScenarioError, match="no such file"):
        load_scenario(tmp_path / "missing.yaml")
    with pytest.raises(ScenarioError, match="is a directory"):
        load_scenario(tmp_path)
    garbage = tmp_path / "garbage.yaml"
    garbage.write_bytes(bytes(range(256)))
    with pytest.raises(ScenarioError, match="not a text file"):
        load_scenario(garbage)


def test_shipped_scenario_loads_with_its_name_and_text():
    sc = load_scenario(ROOT / "scenarios" / "narrow_space.yaml")
    assert sc.name == "narrow_space" and sc.source == GOOD
    assert sc.controller.k_g == 1.4 and sc.controller.k_q == 2.0 and sc.controller.beta == 0.8


def test_cli_bad_input_exits_2_with_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("robots: {count: -3}\n")
    assert main(["run", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("swarm-mj: error:") and "robots.count" in err and len(err.splitlines()) == 1
    assert main(["validate", str(tmp_path / "nope.yaml")]) == 2
    with pytest.raises(SystemExit) as exit_info:
        main(["run"])
    assert exit_info.value.code == 2


def test_compound_regions_convert_to_their_parts():
    """A union of a rotated box and an offset circle, as the distances of their parts say."""
    import numpy as np

    from swarm_mj.geometry import regions
    from swarm_mj.scenario.load import parse_scenario

    text = """
robots: {count: 6, radius: 0.2}
initial: {size: [6.0, 6.0], speed_max: 0.5, min_separation: 1.0}
regions:
  - start: 0.0
    shape: union
    smooth: 0.0
    of:
      - {shape: box, size: [4.0, 2.0], center: [1.0, 0.0], angle: 90.0}
      - {shape: circle, radius: 1.5, center: [-3.0, 1.0]}
      - {shape: polygon, points: [[0.0, 0.0], [2.0, 0.0], [0.0, 2.0]], center: [5.0, 5.0]}
simulation: {duration: 1.0}
"""
    region = parse_scenario(text, "t.yaml").regions[0].to_shape()
    assert isinstance(region, regions.Compound) and region.op == "union" and region.smooth == 0.0
    p = np.random.default_rng(0).uniform(-6, 8, (3000, 2))
    # the box turned by 90 degrees is 2 m wide in x and 4 m tall in y about (1, 0)
    in_box = (np.abs(p[:, 0] - 1.0) <= 1.0) & (np.abs(p[:, 1]) <= 2.0)
    in_disc = np.hypot(p[:, 0] + 3.0, p[:, 1] - 1.0) <= 1.5
    q = p - 5.0
    in_tri = (q[:, 0] >= 0) & (q[:, 1] >= 0) & (q[:, 0] + q[:, 1] <= 2.0)
    np.testing.assert_array_equal(regions.inside(region, p, 0.0), in_box | in_disc | in_tri)


def test_paper_shapes_stay_basic_and_ellipse_parts_are_fine_polygons():
    import numpy as np

    from swarm_mj.geometry import regions
    from swarm_mj.scenario.schema import RegionConfig

    assert RegionConfig(shape="ellipse", radii=(18.0, 5.0)).to_shape() == regions.ellipse(18.0, 5.0)
    part = RegionConfig(shape="ellipse", radii=(4.0, 2.0), center=(1.0, 1.0)).to_part()
    p = np.random.default_rng(1).uniform(-4, 6, (2000, 2))
    level = ((p[:, 0] - 1.0) / 4.0) ** 2 + ((p[:, 1] - 1.0) / 2.0) ** 2
    clear = np.abs(level - 1.0) > 0.01  # away from the boundary the 256-gon and the ellipse agree
    np.testing.assert_array_equal(regions.inside(part, p, 0.0)[clear], (level <= 1.0)[clear])

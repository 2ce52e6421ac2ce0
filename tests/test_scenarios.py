"""Every shipped scenario loads and builds; the smoke scenario and the paper's run pass their checks."""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path

import numpy as np
import pytest
from shipped import shipped_params

from swarm_mj import load_scenario, run_scenario
from swarm_mj.cli.commands import main
from swarm_mj.scenario.expectations import parse_expectation
from swarm_mj.world.model import build_spec

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("path", shipped_params())
def test_shipped_scenario_loads_and_compiles(path):
    sc = load_scenario(path)
    model = build_spec(sc).compile()
    assert model.nu == 2 * sc.robots.count
    assert sc.expect, "a shipped scenario states its expectations"


@pytest.mark.parametrize("dynamics", ["contact", "ideal"])
def test_smoke_passes_its_expectations(dynamics, tmp_path):
    summary = tmp_path / "smoke.json"
    assert main(["run", "smoke", "--dynamics", dynamics, "--quiet", "--summary", str(summary)]) == 0
    assert '"passed": true' in summary.read_text()


def test_smoke_fails_when_its_expectation_cannot_hold(tmp_path, capsys):
    # at t = 0.5 s the robots are still spread over the 12 m start square: that check, and only
    # that one, fails, and it is the one reported
    early = "inside_fraction >= 0.95 at t=0.5"
    text = (ROOT / "scenarios" / "smoke.yaml").read_text().replace("inside_fraction >= 0.95 at t=16", early)
    assert early in text
    bad, summary = tmp_path / "smoke_early.yaml", tmp_path / "s.json"
    bad.write_text(text)
    assert main(["run", str(bad), "--quiet", "--summary", str(summary)]) == 1
    doc = json.loads(summary.read_text())
    assert doc["status"] == "completed" and not doc["passed"]
    failed = [c for c in doc["checks"] if not c["passed"]]
    assert [c["check"] for c in failed] == [early]
    assert failed[0]["observed"] < 0.95 and failed[0]["observed_time"] == pytest.approx(0.5)
    assert len(doc["checks"]) == 7  # every other check of the smoke scenario was evaluated and held
    out = capsys.readouterr().out
    assert re.search(r"FAIL\s+inside_fraction >= 0\.95 at t=0\.5\s+worst: 0\.\d+", out)
    assert "FAILED" in out


@pytest.mark.slow
@pytest.mark.parametrize("dynamics", ["contact", "ideal"])
def test_narrow_space_reproduces_paper_figure_1(dynamics):
    result = run_scenario(load_scenario(ROOT / "scenarios" / "narrow_space.yaml"), dynamics=dynamics)
    failed = [c.expectation.text for c in result.checks if c.verdict == "FAIL"]
    assert result.status == "completed", result.message
    assert not failed


@pytest.mark.slow
def test_shapes_fills_each_compound_shape_at_its_checkpoint():
    """circle -> crescent -> heart -> car (seed 0, contact): every coverage check at t = 10, 20, 30
    and 40 s holds, no contact after t = 5 s, and the robots are inside each region's own outline."""
    from swarm_mj.geometry import regions

    result = run_scenario(load_scenario(ROOT / "scenarios" / "shapes.yaml"), dynamics="contact")
    failed = [c.expectation.text for c in result.checks if c.verdict == "FAIL"]
    assert result.status == "completed", result.message
    assert not failed
    assert result.group_shapes is not None
    for t in (20.0, 30.0, 40.0):
        k = int(round(t / result.scenario.simulation.control_period))
        region = result.group_shapes[k][0]
        assert not regions.is_basic(region)
        rel = result.positions[k] - result.ref_positions[k]
        assert np.mean(regions.distance(region, rel)[0] <= 0.05 * region.size) >= 0.95


def test_narrow_space_1k_is_narrow_space_with_every_length_and_time_times_root_10():
    """docs/narrow_space_1k.yaml (README "One law"): the shipped scenario at 1,000 robots, the
    paper's density and speeds, lengths and times to the mm and the ms."""
    small = load_scenario("narrow_space")
    big = load_scenario(ROOT / "docs" / "narrow_space_1k.yaml")
    k = np.sqrt(10.0)
    assert big.robots == dataclasses.replace(small.robots, count=1000)
    np.testing.assert_allclose(big.initial.size, np.multiply(small.initial.size, k), atol=1e-3)
    assert big.reference == small.reference and big.controller == small.controller
    for a, b in zip(big.regions, small.regions, strict=True):
        assert a.shape == b.shape
        np.testing.assert_allclose([a.start, a.blend], np.multiply([b.start, b.blend], k), atol=1e-3)
        np.testing.assert_allclose(a.radius or a.radii, np.multiply(b.radius or b.radii, k), atol=1e-3)
    for a, b in zip(big.walls, small.walls, strict=True):
        np.testing.assert_allclose([*a.center, *a.size], np.multiply([*b.center, *b.size], k), atol=1e-3)
    assert abs(big.simulation.duration - k * small.simulation.duration) < 1e-3
    # the checks are narrow_space's, bound for bound, at its times times sqrt(10)
    big_checks = [parse_expectation(text) for text in big.expect]
    small_checks = [parse_expectation(text) for text in small.expect]
    assert [(e.metric, e.op, e.value, e.mode) for e in big_checks] == \
        [(e.metric, e.op, e.value, e.mode) for e in small_checks]
    np.testing.assert_allclose([e.time for e in big_checks if e.time is not None],
                               [k * e.time for e in small_checks if e.time is not None], atol=1e-3)
    assert [e.time is None for e in big_checks] == [e.time is None for e in small_checks]


def test_narrow_space_10k_is_narrow_space_times_10_with_each_shape_held_until_it_fills():
    """scenarios/narrow_space_10k.yaml (README "Narrow space at 10,000 robots"): every length of
    narrow_space times 10 (the paper's density, the robots and the controller unchanged), the
    circle's forming and the blends times 10, and then the two holds the measured fill times ask
    for: the walls 500 m (100 s at the reference's 5 m/s) farther on, so the ellipse is checked
    150 s after it is complete, and the returned circle 60 s after. The checks are narrow_space's,
    bound for bound."""
    small = load_scenario("narrow_space")
    big = load_scenario("narrow_space_10k")
    k = 10.0
    assert big.robots == dataclasses.replace(small.robots, count=10_000)
    np.testing.assert_allclose(big.initial.size, np.multiply(small.initial.size, k))
    assert big.initial.speed_max == small.initial.speed_max
    assert big.reference == small.reference and big.controller == small.controller
    for a, b in zip(big.regions, small.regions, strict=True):
        assert a.shape == b.shape and a.blend == pytest.approx(k * b.blend)
        np.testing.assert_allclose(a.radius or a.radii, np.multiply(b.radius or b.radii, k))
    ellipse_done = big.regions[1].start + big.regions[1].blend
    circle_done = big.regions[2].start + big.regions[2].blend
    assert big.regions[1].start == pytest.approx(k * small.regions[1].start)
    hold = 500.0 / big.reference.velocity[0]  # s: the walls' shift at the reference's speed
    assert big.regions[2].start == pytest.approx(k * small.regions[2].start + hold)
    for a, b in zip(big.walls, small.walls, strict=True):
        np.testing.assert_allclose(a.center, np.multiply(b.center, k) + [500.0, 0.0])
        np.testing.assert_allclose(a.size, np.multiply(b.size, k))
    big_checks = [parse_expectation(text) for text in big.expect]
    small_checks = [parse_expectation(text) for text in small.expect]
    check_times = sorted({e.time for e in big_checks if e.mode == "at"})
    assert check_times == [k * 10.0, ellipse_done + 150.0, circle_done + 60.0]  # narrow_space: 10, 20, 30 s
    assert [(e.metric, e.op, e.value, e.mode) for e in big_checks] == \
        [(e.metric, e.op, e.value, e.mode) for e in small_checks]
    assert [e.time for e in big_checks if e.mode == "after"] == \
        [k * e.time for e in small_checks if e.mode == "after"]  # contacts from t = 50 s
    assert big.simulation.duration == pytest.approx(circle_done + 70.0)


def test_the_x10_schedule_kept_in_docs_is_the_shipped_10k_file_without_its_holds():
    """docs/narrow_space_10k_x10.yaml, which the README's earlier 10,000-robot runs used: the shipped
    file with every time x 10 too, so without the 100 s of hold (walls 500 m nearer, the circle's
    return 100 s earlier, checks at 100, 200 and 300 s, 310 s in all)."""
    shipped = load_scenario("narrow_space_10k")
    x10 = load_scenario(ROOT / "docs" / "narrow_space_10k_x10.yaml")
    small = load_scenario("narrow_space")
    assert x10.robots == shipped.robots and x10.controller == shipped.controller
    assert x10.regions[:2] == shipped.regions[:2]
    assert x10.regions[2] == dataclasses.replace(shipped.regions[2], start=shipped.regions[2].start - 100.0)
    for a, b in zip(x10.walls, shipped.walls, strict=True):
        np.testing.assert_allclose(a.center, np.subtract(b.center, [500.0, 0.0]))
    checks = [parse_expectation(text) for text in x10.expect]
    assert sorted({e.time for e in checks if e.mode == "at"}) == [100.0, 200.0, 300.0]
    assert x10.simulation.duration == pytest.approx(10.0 * small.simulation.duration)


@pytest.mark.slow
def test_narrow_space_10k_starts_within_its_memory_and_keeps_a_sample_every_0_25_s():
    """narrow_space_10k's first second: 10,000 robots step, no robot starts inside another or a
    wall, and the run keeps one sample per 0.25 s (every 25th control step), which is what lets
    its 460 s fit in memory."""
    from swarm_mj.files.inputs import LIMITS
    from swarm_mj.scenario.budget import estimate_memory

    sc = load_scenario("narrow_space_10k")
    assert sc.robots.count == 10_000
    assert sum(estimate_memory(sc).values()) / 1e6 < LIMITS["memory_mb"].value()
    result = run_scenario(sc, duration=1.0)
    assert result.status == "completed", result.message
    np.testing.assert_allclose(result.times, np.arange(0.0, 1.0 + 1e-9, 0.25), atol=1e-12)
    assert result.positions.shape == (5, 10_000, 2)
    assert result.metrics["min_distance"][0] >= 0.6 - 1e-9  # the start's min_separation
    assert result.metrics["wall_penetrations"].max() == 0

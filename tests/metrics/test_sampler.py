"""The scenarios' coverage and density checks fail on configurations that do not fill their shape."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from test_coverage import R, band, lattice_fill, rim_lined_band, rim_ring, sunflower, uniform_disc

from swarm_mj.geometry import regions
from swarm_mj.law.paper import ControlOutput
from swarm_mj.metrics.sampler import Formation, MetricSampler, coverage
from swarm_mj.plant.forces import Plant
from swarm_mj.run.loop import run_scenario
from swarm_mj.scenario.expectations import evaluate, parse_expectation
from swarm_mj.scenario.load import load_scenario

ROOT = Path(__file__).resolve().parents[2]
CIRCLE = regions.circle(R)


def one_formation(p: np.ndarray, shape: regions.Shape = CIRCLE, groups=None) -> list[Formation]:
    g = np.zeros(len(p), dtype=np.int64) if groups is None else groups
    return [Formation(np.arange(len(p)), shape, np.zeros(2), g)]


def checks_at(scenario: str, t: float) -> list[str]:
    """The scenario's coverage checks at time t (all of them hold at one sample)."""
    sc = load_scenario(ROOT / "scenarios" / f"{scenario}.yaml")
    when = "at end" if t < 0 else f"at t={t:g}"
    return [e for e in sc.expect if e.endswith(when) and parse_expectation(e).metric != "inside_fraction"]


def failed(values: dict[str, float], texts: list[str]) -> list[str]:
    times = np.array([0.0])
    series = {k: np.array([v]) for k, v in values.items()}
    out = []
    for text in texts:
        exp = parse_expectation(text)
        exp = type(exp)(exp.text, exp.metric, exp.op, exp.value, "end", None)
        if not evaluate(exp, times, series).passed:
            out.append(text)
    return out


@pytest.mark.parametrize("scenario, t", [("narrow_space", 10), ("narrow_space", 30), ("robot_loss", 30),
                                         ("merging", 20), ("merging", -1)])
def test_scenario_coverage_checks_pass_a_filled_circle_and_fail_the_rim_and_the_band(scenario, t):
    texts = checks_at(scenario, t)
    assert len([x for x in texts if parse_expectation(x).metric in
                ("mean_sq_radius", "rim_share", "empty_circle", "empty_area")]) == 5
    n = 33 if scenario == "robot_loss" else 100
    p = lattice_fill(lambda q: np.hypot(*q.T) <= R, n)
    filled = coverage(one_formation(p), p)
    texts = [x for x in texts if not parse_expectation(x).metric.startswith(("density", "merge"))]
    assert failed(filled, texts) == []
    p = rim_ring(n, R)
    ring = coverage(one_formation(p), p)
    assert set(failed(ring, texts)) >= {x for x in texts if "rim_share" in x or "empty" in x}
    for make in (band, rim_lined_band):
        p = make(n)
        values = coverage(one_formation(p), p)
        # the empty caps above |y| = 5.1 m (with 33 robots the even band also reads mean rho^2 < 0.42)
        assert any("empty_area" in x for x in failed(values, texts))


def test_coverage_reads_members_from_the_live_positions():
    p = sunflower(100, R)
    values = coverage(one_formation(p), p)
    assert values["mean_sq_radius"] == pytest.approx(0.5, abs=0.01)
    assert values["empty_area"] == 0.0
    # the same robots read against a shifted reference: most are outside, on one side
    shifted = coverage([Formation(np.arange(100), CIRCLE, np.array([8.0, 0.0]), np.zeros(100, np.int64))], p)
    assert shifted["mean_sq_radius"] > 0.9


def test_mean_sq_radius_reports_the_formation_farthest_from_an_even_fill():
    even = sunflower(80, R)
    crowded = rim_ring(20, 5.0) + np.array([0.0, -20.0])
    p = np.concatenate([even, crowded])
    forms = [Formation(np.arange(80), CIRCLE, np.zeros(2), np.zeros(80, np.int64)),
             Formation(np.arange(80, 100), regions.circle(5.0), np.array([0.0, -20.0]),
                       np.ones(20, np.int64))]
    values = coverage(forms, p)
    assert values["mean_sq_radius"] == pytest.approx(0.97**2)
    assert values["rim_share"] == 1.0
    assert values["density_ratio"] != values["density_ratio"]  # NaN: no formation holds two groups


def test_density_checks_fail_for_a_compressed_group():
    """Merging's end checks: B's 20 robots packed at twice the density of A's 80 in one formation
    fail the ratio; the same robots spread alike pass it."""
    merged = regions.circle(5.0 * np.sqrt(5.0))
    inner = np.sqrt(20 / 100 / 2) * merged.a  # B's disc: a tenth of the area for a fifth of the robots
    pool = uniform_disc(4000, merged.a, 1)
    b = pool[np.hypot(*pool.T) <= inner][:20]
    a = pool[np.hypot(*pool.T) > inner][:80]
    p = np.concatenate([b, a])
    groups = np.r_[np.ones(20, np.int64), np.zeros(80, np.int64)]
    texts = [x for x in checks_at("merging", -1) if "density_ratio" in x]
    assert len(texts) == 2
    compressed = coverage([Formation(np.arange(100), merged, np.zeros(2), groups)], p)
    assert failed(compressed, texts) == ["density_ratio <= 1.2 at end"]
    even = sunflower(100, merged.a)
    every_fifth = (np.arange(100) % 5 == 0).astype(np.int64)
    alike = coverage([Formation(np.arange(100), merged, np.zeros(2), every_fifth)], even)
    assert failed(alike, texts) == []


def test_merge_density_change_check_fails_when_the_merged_swarm_is_compressed():
    texts = [x for x in checks_at("merging", -1) if "merge_density_change" in x]
    assert len(texts) == 2
    assert failed({"merge_density_change": 0.0}, texts) == []
    # the 100 robots squeezed into the smaller circle's area: density x 1.25 (radius / sqrt(1.25))
    assert failed({"merge_density_change": 0.25}, texts) == ["merge_density_change <= 0.15 at end"]
    assert failed({"merge_density_change": -0.25}, texts) == ["merge_density_change >= -0.15 at end"]


def test_contact_checks_are_not_applicable_in_the_ideal_dynamics():
    sc = load_scenario(ROOT / "scenarios" / "smoke.yaml",
                       {"expect": "[robot_robot_contacts == 0 after t=2, min_distance > 0.4 after t=2]"})
    ideal = run_scenario(sc, dynamics="ideal", duration=2.5)
    assert [c.verdict for c in ideal.checks] == ["n/a", "PASS"]
    assert ideal.summary()["checks"][0]["passed"] == "n/a"
    contact = run_scenario(sc, dynamics="contact", duration=2.5)
    assert contact.checks[0].applicable and contact.checks[0].verdict in ("PASS", "FAIL")


def test_merge_sensed_time_is_when_robots_of_two_groups_first_sense_each_other():
    sc = load_scenario(ROOT / "scenarios" / "merging.yaml")
    group = np.asarray(sc.group_of_robot(), dtype=np.int64)
    sampler = MetricSampler(sc, sc.controller, Plant("none", {}, "none", {}, np.zeros(100)), group)
    n = len(group)
    a, b = int(np.flatnonzero(group == 0)[0]), int(np.flatnonzero(group == 1)[0])
    a2 = int(np.flatnonzero(group == 0)[1])
    shapes = (regions.circle(10.0), regions.circle(5.0))
    refs = np.array([[0.0, 0.0], [0.0, -20.0]])
    p = np.where(group[:, None] == 0, 0.0, -20.0) * np.array([0.0, 1.0]) + np.zeros((n, 2))

    def out(pairs):
        z = np.zeros((n, 2))
        return ControlOutput(z, z, z, np.zeros(n), pairs, np.full(n, 2.0), np.zeros(n))

    def at(t, pairs):
        return sampler.sample(t, out(pairs), shapes, refs, np.zeros((2, 2)), p, np.zeros((n, 2)),
                              np.ones(n, bool), (0, 1), None, (0, 0))["merge_sensed_time"]

    same = (np.array([a]), np.array([a2]))
    assert np.isnan(at(1.0, same))  # pairs within one group do not count
    assert at(2.0, (np.array([a]), np.array([b]))) == 2.0
    assert at(3.0, same) == 2.0  # the first time is kept


def test_coverage_at_the_checked_times_equals_coverage_evaluated_every_sample(monkeypatch):
    """The lower coverage rate changes no check: with the checks at times off the 2 s grid (one
    on a tie between two samples), each check's outcome, observed value and time equal those of
    the same run with coverage evaluated at every sample."""
    import swarm_mj.metrics.sampler as metrics
    from swarm_mj.scenario.load import parse_scenario

    text = (ROOT / "scenarios" / "smoke.yaml").read_text().split("expect:")[0] + "\n".join([
        "expect:",
        "  - mean_sq_radius <= 1.5 at t=1.37",
        "  - rim_share <= 0.6 at t=1.375",  # halfway between the samples at 1.37 and 1.38 s
        "  - empty_circle <= 3.0 at t=2.9",
        "  - empty_area >= 0.5 at t=2.9",  # one that fails
        "  - local_density >= 0.1 at end",
        "  - inside_fraction >= 0.0 at t=1.0",
    ]) + "\n"
    sc = parse_scenario(text, "coverage_rate.yaml")
    lowered = run_scenario(sc, duration=3.0)
    assert 137 in MetricSampler(sc, sc.controller, Plant("none", {}, "none", {}, np.zeros(12)),
                                np.zeros(12, dtype=np.int64)).checkpoints
    monkeypatch.setattr(metrics, "COVERAGE_PERIOD", sc.simulation.control_period)
    every = run_scenario(sc, duration=3.0)
    np.testing.assert_array_equal(lowered.positions, every.positions)
    assert [(c.passed, c.observed, c.observed_time) for c in lowered.checks] == [
        (c.passed, c.observed, c.observed_time) for c in every.checks]
    assert [c.passed for c in lowered.checks] == [True, True, True, False, True, True]
    # between evaluations the lowered series holds the last evaluated value, and differs from fresh
    fresh, held = every.metrics["empty_area"], lowered.metrics["empty_area"]
    assert held[150] == held[137] and held[150] != fresh[150]
    assert held[0] == fresh[0] and held[137] == fresh[137] and held[-1] == fresh[-1]

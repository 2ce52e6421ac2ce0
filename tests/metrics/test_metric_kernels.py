"""The compiled per-sample metrics (swarm_mj.metrics.kernels) against the numpy reference
(MetricSampler.reference_values), on samples captured from real runs of shipped scenarios and on
edge cases made from them; and coverage's compiled searches against numpy's.

Counts, fractions of counts, maxima and minima must agree exactly (both make the same decisions
from the same arithmetic); means and norms to 1e-12 relative (the kernel sums robot by robot,
numpy pairwise).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from swarm_mj.geometry import regions
from swarm_mj.geometry.neighbors import nearest_distance
from swarm_mj.metrics import coverage as cv
from swarm_mj.metrics import kernels as mk
from swarm_mj.metrics.kernels import RESULT_NAMES
from swarm_mj.metrics.sampler import Formation, MetricSampler, coverage
from swarm_mj.run.loop import Simulation
from swarm_mj.scenario.load import load_scenario
from swarm_mj.scenario.registry import scenario_path

TOL = 1e-12
EXACT = {"inside_fraction", "max_violation", "min_distance", "wall_penetrations", "pillar_clearance",
         "saturated_fraction", "live_robots", "density"}


def _capture(name: str, overrides: dict[str, str], duration: float, every: int):
    """Run a shipped scenario briefly and keep every ``every``-th sample's inputs (copies)."""
    sim = Simulation(load_scenario(scenario_path(name), overrides), duration=duration)
    captured = []
    original = sim.metrics.sample

    def recording(t, out, shapes, refs, v_refs, p, v, active, label, merge_start, contacts,
                  contact_force=0.0, last=False, force=None, sensed_pairs=None):
        if len(captured) * every <= recording.calls:
            copy = (lambda x: x.copy() if isinstance(x, np.ndarray) else x)
            out_copy = None if out is None else type(out)(
                *(tuple(a.copy() for a in x) if isinstance(x, tuple) else copy(x) for x in out))
            captured.append((out_copy, shapes, refs.copy(), v_refs.copy(), p.copy(), v.copy(),
                             active.copy(), label, force.copy()))
        recording.calls += 1
        return original(t, out, shapes, refs, v_refs, p, v, active, label, merge_start, contacts,
                        contact_force, last, force, sensed_pairs)

    recording.calls = 0
    sim.metrics.sample = recording
    assert sim.run().status == "completed"
    return sim, captured


@pytest.fixture(scope="module")
def runs():
    # narrow_space: 100 robots through a gap between walls; merging: two groups, two regions;
    # robot_loss with an early failure: robots that are no longer live; obstacles: pillars
    return {
        "narrow_space": _capture("narrow_space", {}, 1.5, 30),
        "merging": _capture("merging", {}, 1.5, 30),
        "robot_loss": _capture("robot_loss", {"events.0.fail.time": "0.5"}, 1.5, 30),
        "obstacles": _capture("obstacles", {}, 0.6, 20),
    }


def _samplers(sim):
    args = (sim.scenario, sim.params, sim.plant, sim.group)
    return MetricSampler(*args, compiled=True), MetricSampler(*args, compiled=False)


def _assert_same(fast: MetricSampler, ref: MetricSampler, inputs) -> dict[str, float]:
    """Both paths on one sample's inputs; returns the reference's values by name."""
    assert fast.kernel_applies(inputs[1])
    got = dict(zip(RESULT_NAMES, fast.values(*inputs), strict=True))
    want = dict(zip(RESULT_NAMES, ref.reference_values(*inputs), strict=True))
    for name, b in want.items():
        a = got[name]
        assert isinstance(a, float), name
        if math.isnan(b):
            assert math.isnan(a), (name, a)
        elif name in EXACT:
            assert a == b, (name, a, b)
        else:
            assert abs(a - b) <= TOL * abs(b), (name, a, b)
    return want


@pytest.mark.parametrize("name", ["narrow_space", "merging", "robot_loss", "obstacles"])
def test_kernel_matches_the_reference_on_captured_samples(runs, name):
    sim, captured = runs[name]
    assert len(captured) >= 3
    fast, ref = _samplers(sim)
    seen = [_assert_same(fast, ref, inputs) for inputs in captured]
    # the samples exercise what each scenario is there for
    assert all(0.0 < s["min_distance"] <= fast.metric_range for s in seen)
    assert any(s["min_distance"] < fast.metric_range for s in seen)  # robots that near each other
    if name == "narrow_space":
        assert sim.scenario.walls
    if name == "merging":
        assert all(len(inputs[1]) == 2 for inputs in captured)
    if name == "robot_loss":
        assert any(not inputs[6].all() for inputs in captured)
        assert any(s["live_robots"] < len(sim.group) for s in seen)
    if name == "obstacles":
        assert all(np.isfinite(s["pillar_clearance"]) for s in seen)


def test_robots_outside_the_region_inside_walls_and_saturated(runs):
    sim, captured = runs["narrow_space"]
    fast, ref = _samplers(sim)
    out, shapes, refs, v_refs, p, v, active, label, force = captured[-1]
    p = p.copy()
    p[::3] = refs[0] + 3.0 * (p[::3] - refs[0])  # a third of them well outside the region
    lo, hi = fast._wall_lo, fast._wall_hi
    p[1:6] = (lo[0] + hi[0]) / 2  # five robots with their centres inside a wall
    p[10] = (hi[0, 0], (lo[0, 1] + hi[0, 1]) / 2)  # one on a wall's face: not inside
    p[11] = ((lo[0, 0] + hi[0, 0]) / 2, lo[0, 1])
    force = force.copy()
    force[2:9, 0] = sim.scenario.robots.force_limit * 1.5  # saturated, clipped in the effort
    # the law's pairs are of the captured positions: short ranges send both to their own search
    out = out._replace(ranges=np.full_like(out.ranges, 0.5 * fast.metric_range))
    want = _assert_same(fast, ref, (out, shapes, refs, v_refs, p, v, active, label, force))
    assert want["wall_penetrations"] == 5.0
    assert want["max_violation"] > 0.0 and want["inside_fraction"] < 1.0
    assert want["saturated_fraction"] >= 7 / len(p)
    assert want["min_distance"] == 0.0  # the five robots share one point


@pytest.mark.parametrize("shrink", [1.0, 0.2])
def test_a_ring_rotated_with_a_robot_at_its_centre(runs, shrink):
    # the hole's branch and the rotated frame, and violation's fallback radius at rho = 0; shrunk
    # towards the centre, the worst violation is a robot in the hole
    sim, captured = runs["narrow_space"]
    fast, ref = _samplers(sim)
    out, _, refs, v_refs, p, v, active, label, force = captured[-1]
    ring = (regions.Shape(a=6.0, b=4.0, a_in=2.5, b_in=1.5, angle=0.7),)
    p = refs[0] + shrink * (p - refs[0])
    p[0] = refs[0]
    want = _assert_same(fast, ref, (out, ring, refs, v_refs, p, v, active, label, force))
    assert want["max_violation"] > 0.0 and 0.0 < want["inside_fraction"] < 1.0
    if shrink < 1.0:  # the worst robot is in the hole
        rel = p[active] - refs[0]
        assert regions.normalized_level(ring[0], rel)[1][np.argmax(regions.violation(ring[0], rel))] < 1.0


def test_the_grid_search_finds_the_closest_pair():
    # random swarms from 2 to 2,000 robots, spread and dense, some far off: the kernel's grid
    # against numpy's dense or grid pair search (``neighbor_pairs``)
    rng = np.random.default_rng(3)
    sc = load_scenario(scenario_path("smoke"))
    sim = Simulation(sc, duration=0.02)
    fast, ref = _samplers(sim)
    for n, side in [(2, 0.5), (3, 3.0), (40, 5.0), (400, 20.0), (2000, 60.0), (2000, 6.0)]:
        p = rng.uniform(-side, side, (n, 2))
        p[: n // 10] *= 30.0  # stragglers far off the swarm
        v = rng.normal(size=(n, 2))
        group = np.zeros(n, dtype=np.int64)
        fast.group = ref.group = group
        fast._scratch = None
        inputs = (None, (regions.circle(side),), np.zeros((1, 2)), np.zeros((1, 2)), p, v,
                  np.ones(n, dtype=bool), (0,), np.zeros((n, 2)))
        want = _assert_same(fast, ref, inputs)
        dx, dy = p[:, None, 0] - p[None, :, 0], p[:, None, 1] - p[None, :, 1]
        d = np.sqrt(dx * dx + dy * dy)  # as both compute it (np.hypot can differ by an ulp)
        d[np.arange(n), np.arange(n)] = np.inf
        assert want["min_distance"] == min(float(d.min()), fast.metric_range)


def test_no_live_robot_and_one(runs):
    sim, captured = runs["robot_loss"]
    fast, ref = _samplers(sim)
    out, shapes, refs, v_refs, p, v, active, label, force = captured[-1]
    none = np.zeros_like(active)
    want = _assert_same(fast, ref, (out, shapes, refs, v_refs, p, v, none, label, force))
    assert want["live_robots"] == 0.0 and want["control_effort"] == 0.0
    assert want["min_distance"] == fast.metric_range
    one = none.copy()
    one[np.flatnonzero(active)[0]] = True
    want = _assert_same(fast, ref, (out, shapes, refs, v_refs, p, v, one, label, force))
    assert want["live_robots"] == 1.0 and want["min_distance"] == fast.metric_range


def test_without_the_law_internals(runs):
    # a controller with no internals: the law's metrics are NaN both ways; the minimum distance
    # then comes from the kernel's own grid search, not from the law's pairs
    sim, captured = runs["merging"]
    fast, ref = _samplers(sim)
    for out, *rest in captured:
        want = _assert_same(fast, ref, (None, *rest))
        assert math.isnan(want["consensus_error"]) and math.isnan(want["mean_range"])
        with_pairs = _assert_same(fast, ref, (out, *rest))
        assert with_pairs["min_distance"] == want["min_distance"]


def test_short_ranges_use_the_grid_search(runs):
    # ranges below the metric range: the law's pairs do not hold every close pair
    sim, captured = runs["narrow_space"]
    fast, ref = _samplers(sim)
    out, *rest = captured[-1]
    short = out._replace(ranges=np.full_like(out.ranges, 0.1), pairs=(np.zeros(0, np.int64),) * 2)
    want = _assert_same(fast, ref, (short, *rest))
    assert want["min_distance"] < fast.metric_range


def test_compound_regions_take_the_reference(runs):
    sim, captured = runs["narrow_space"]
    fast, _ = _samplers(sim)
    out, shapes, *rest = captured[-1]
    poly = (regions.Polygon(((-5.0, -5.0), (5.0, -5.0), (0.0, 6.0))),)
    assert fast.kernel_applies(shapes) and not fast.kernel_applies(poly)
    np.testing.assert_equal(fast.values(out, poly, *rest), fast.reference_values(out, poly, *rest))


def test_whole_run_series_agree_with_the_reference_sampler():
    # the step loop with either sampler: every metric's series, coverage included
    sc = load_scenario(scenario_path("merging"))
    series = []
    for compiled in (True, False):
        sim = Simulation(sc, duration=1.0)
        sim.metrics = MetricSampler(sim.scenario, sim.params, sim.plant, sim.group, compiled=compiled)
        series.append(sim.run().metrics)
    for name, want in series[1].items():
        got = series[0][name]
        both_nan = np.isnan(got) & np.isnan(want)
        rel = np.abs(got - want)[~both_nan] / np.maximum(np.abs(want[~both_nan]), 1e-300)
        assert np.all((got[~both_nan] == want[~both_nan]) | (rel <= TOL)), name


# --- coverage's searches ------------------------------------------------------------------------------


@pytest.mark.parametrize("k, n, cell", [(5, 1, 1.0), (400, 9, 0.5), (3000, 300, 0.3), (20000, 2500, 0.2)])
def test_nearest_distance_is_the_exact_nearest_site(k, n, cell):
    rng = np.random.default_rng(k)
    points = rng.uniform(-10.0, 10.0, (k, 2))
    sites = rng.uniform(-6.0, 6.0, (n, 2))  # points both inside and well outside their spread
    dx, dy = points[:, None, 0] - sites[None, :, 0], points[:, None, 1] - sites[None, :, 1]
    exact = np.sqrt(np.min(dx * dx + dy * dy, axis=1))
    np.testing.assert_array_equal(mk.nearest_distance(points, sites, cell), exact)
    cap = rng.uniform(0.0, 3.0, k)
    np.testing.assert_array_equal(mk.nearest_distance(points, sites, cell, cap=cap), np.minimum(exact, cap))
    # numpy's search agrees to the rounding of its expanded |p|^2 - 2 p.s + |s|^2
    np.testing.assert_allclose(nearest_distance(points, sites, cell), exact, rtol=1e-9)
    assert np.all(np.isinf(mk.nearest_distance(points, sites[:0], cell)))
    # the nearest site's index: the dense argmin (random sites: no ties)
    np.testing.assert_array_equal(mk.nearest_site(points, sites, cell), np.argmin(dx * dx + dy * dy, axis=1))
    assert np.all(mk.nearest_site(points, sites[:0], cell) == -1)


@pytest.mark.parametrize("n", [7, 40, 700])
@pytest.mark.parametrize("layout", ["even", "line", "clustered"])
def test_kth_nearest_is_the_dense_search(n, layout):
    rng = np.random.default_rng(n)
    p = rng.uniform(-10.0, 10.0, (n, 2))
    if layout == "line":
        p[:, 1] = 0.0
    if layout == "clustered":
        p[: n // 2] = 5.0 + 0.01 * p[: n // 2]
    np.testing.assert_array_equal(mk.kth_nearest(p, cv.DENSITY_K), cv.reference_knn_radius(p))


def _reference_searches(monkeypatch):
    """coverage with numpy's searches, as it was computed before the kernels."""
    def nearest(points, sites, cell, cap=None):
        d = nearest_distance(points, sites, cell)
        return d if cap is None else np.minimum(d, cap)

    monkeypatch.setattr(cv, "nearest_distance", nearest)
    monkeypatch.setattr(cv, "kth_nearest", lambda p, k: cv.reference_knn_radius(p, k))
    monkeypatch.setattr(cv, "disc_shares", lambda shape, p, r_k, disc: cv.disc_share_reference(shape, p, r_k))


def _formations(sim, inputs):
    _, shapes, refs, _, p, _, active, label, _ = inputs
    gl = sim.group[active]
    forms = [Formation(np.flatnonzero(np.asarray(label)[gl] == f), shapes[f], refs[f],
                       gl[np.asarray(label)[gl] == f]) for f in np.unique(np.asarray(label)[gl])]
    return forms, p[active]


@pytest.mark.parametrize("name", ["narrow_space", "merging", "robot_loss"])
def test_coverage_values_are_unchanged_by_the_kernels(runs, name, monkeypatch):
    sim, captured = runs[name]
    fast = [coverage(*_formations(sim, inputs)) for inputs in captured[::2]]
    _reference_searches(monkeypatch)
    for got, inputs in zip(fast, captured[::2], strict=True):
        want = coverage(*_formations(sim, inputs))
        assert got.keys() == want.keys()
        for key, b in want.items():
            assert (math.isnan(b) and math.isnan(got[key])) or abs(got[key] - b) <= 1e-9 * abs(b), key


def test_coverage_of_a_thousand_robots_is_unchanged(monkeypatch):
    # big enough for numpy's cell search and its dense fallback; a ring with a rotated ellipse
    rng = np.random.default_rng(5)
    ring = regions.Shape(a=30.0, b=18.0, a_in=8.0, b_in=5.0, angle=0.4)
    p = rng.uniform(-32.0, 32.0, (4000, 2))
    p = p[regions.inside(ring, p, 0.05)][:1000]
    groups = (np.arange(len(p)) % 3 == 0).astype(np.int64)
    forms = [Formation(np.arange(len(p)), ring, np.zeros(2), groups)]
    got = coverage(forms, p)
    _reference_searches(monkeypatch)
    want = coverage(forms, p)
    for key, b in want.items():
        assert abs(got[key] - b) <= 1e-9 * abs(b), key
    assert 0.0 < want["empty_area"] < 1.0 and np.isfinite(want["density_ratio"])


@pytest.mark.parametrize("shape", [regions.circle(6.0),
                                   regions.Shape(a=7.0, b=4.0, a_in=2.0, b_in=1.2, angle=0.9)])
def test_disc_shares_count_as_regions_inside_counts(shape):
    # discs wholly inside, wholly outside and across both boundaries, of many sizes
    rng = np.random.default_rng(11)
    rel = rng.uniform(-9.0, 9.0, (3000, 2))
    r_k = rng.uniform(0.01, 3.0, 3000)
    got = mk.disc_shares(shape, rel, r_k, regions.UNIT_DISC)
    want = cv.disc_share_reference(shape, rel, r_k)
    np.testing.assert_array_equal(got, want)
    assert np.any(want == 0.0) and np.any(want == 1.0) and np.any((want > 0.0) & (want < 1.0))

"""Failure and merge events, groups and the adaptive detection range: physical and control facts."""

from __future__ import annotations

import math
import textwrap
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from references import lens_area

from swarm_mj import ScenarioError, load_scenario, parse_scenario, run_scenario
from swarm_mj.geometry import regions
from swarm_mj.law import paper as ctl
from swarm_mj.run.loop import Simulation
from swarm_mj.world.events import Formations, choose_failures
from swarm_mj.world.initial import sample_initial_state

ROOT = Path(__file__).resolve().parents[2]

TWO_GROUPS = textwrap.dedent("""
robots: {count: 12, radius: 0.2}
groups:
  - {name: A, count: 8, initial: {center: [0, 0], size: [10, 10], speed_max: 0.5},
     reference: {position: [0, 0], velocity: [1.0, -0.1]}, regions: [{shape: circle, radius: 4}]}
  - {name: B, count: 4, color: [0.2, 0.3, 0.9], initial: {center: [0, -12], size: [6, 6], speed_max: 0.5},
     reference: {position: [0, -10], velocity: [1.0, 0.13]}, regions: [{shape: circle, radius: 2}]}
events:
  - merge: {groups: [A, B], trigger: touch, velocity: [1.0, 0.0], blend: 2.0}
simulation: {duration: 20.0, dynamics: ideal}
""")

LOSS = textwrap.dedent("""
robots: {count: 9, radius: 0.2}
initial: {center: [0, 0], size: [8, 8], speed_max: 0.3, min_separation: 1.5}
reference: {velocity: [0.0, 0.0]}
regions: [{shape: circle, radius: 4}]
events:
  - fail: {time: 0.5, robots: [0, 1, 2], mode: MODE}
plant: {dynamics: {model: none}, disturbance: {model: none}}
simulation: {duration: 2.0}
""")


@pytest.mark.parametrize("text, pattern", [
    (TWO_GROUPS.replace("count: 12", "count: 13"), r"robots\.count: 13 must equal the sum of the groups' counts \(12\)"),  # noqa: E501
    (TWO_GROUPS + "regions: [{shape: circle, radius: 3}]", r"regions: not allowed with groups"),
    (TWO_GROUPS.replace("groups: [A, B]", "groups: [A, C]"), r"events\[0\]\.merge\.groups\[1\]: 'C' is not a group"),  # noqa: E501
    (TWO_GROUPS.replace("name: B", "name: A"), r"groups\[1\]\.name: 'A' is used twice"),
    (TWO_GROUPS.replace("color: [0.2, 0.3, 0.9]", "color: [2, 0, 0]"), r"groups\[1\]\.color\[0\]: 2\.0 must be in \[0, 1\]"),  # noqa: E501
    (LOSS.replace("robots: [0, 1, 2]", "robots: [0], fraction: 0.5"), r"events\[0\]\.fail: give exactly one of robots"),  # noqa: E501
    (LOSS.replace("robots: [0, 1, 2]", "robots: [9]"), r"events\[0\]\.fail\.robots\[0\]: 9 is not a robot index"),  # noqa: E501
    (LOSS.replace("mode: MODE", "mode: explode"), r"events\[0\]\.fail\.mode: 'explode' is not allowed; use one of 'vanish', 'inert'"),  # noqa: E501
    (LOSS.replace("- fail:", "- {}\n  - fail:"), r"events\[0\]: an event is one mapping with exactly one key"),  # noqa: E501
    (LOSS.replace("time: 0.5", "time: 9.0"), r"events\[0\]\.fail\.time: 9\.0 must be within the run"),
])
def test_bad_events_and_groups_get_one_line_messages(text, pattern):
    with pytest.raises(ScenarioError, match=pattern):
        parse_scenario(text.replace("MODE", "vanish"), "bad.yaml")


def test_set_reaches_into_lists_of_events():
    sc = load_scenario(ROOT / "scenarios" / "robot_loss.yaml", {"events.0.fail.mode": "inert"})
    assert sc.events[0].fail is not None and sc.events[0].fail.mode == "inert"
    with pytest.raises(ScenarioError, match=r"--set events\.5\.fail\.mode: 5 is not an index"):
        load_scenario(ROOT / "scenarios" / "robot_loss.yaml", {"events.5.fail.mode": "inert"})


def test_groups_start_in_their_own_areas_apart_and_are_numbered_in_order():
    sc = parse_scenario(TWO_GROUPS, "two.yaml")
    start = sample_initial_state(sc)
    assert sc.group_of_robot() == (0,) * 8 + (1,) * 4
    assert np.all(np.abs(start.positions[:8]) <= 5.0)
    assert np.all(np.abs(start.positions[8:] - [0.0, -12.0]) <= 3.0)
    d = np.linalg.norm(start.positions[:, None] - start.positions[None], axis=2) + 99 * np.eye(12)
    assert d.min() >= sc.groups[0].initial.min_separation


def test_a_fraction_fails_drawn_from_the_seed_among_the_working():
    ev = replace(parse_scenario(LOSS.replace("MODE", "vanish"), "l.yaml").events[0].fail,
                 robots=(), fraction=0.6667)
    alive = np.ones(100, bool)
    group = np.zeros(100, np.int64)
    a = choose_failures(ev, 0, 3, alive, group, ("all",))
    assert len(a) == 67 and len(set(a.tolist())) == 67
    np.testing.assert_array_equal(a, choose_failures(ev, 0, 3, alive, group, ("all",)))
    assert not np.array_equal(a, choose_failures(ev, 0, 4, alive, group, ("all",)))
    alive[:50] = False
    b = choose_failures(ev, 0, 3, alive, group, ("all",))
    assert len(b) == round(0.6667 * 50) and np.all(b >= 50)


def test_merge_starts_when_the_circles_touch_at_the_area_weighted_centre():
    sc = parse_scenario(TWO_GROUPS, "two.yaml")
    f = Formations(sc)
    touch = (10.0 - 6.0) / 0.23  # the centres close at 0.23 m/s until 4 + 2 m apart
    t = 0.0
    while f.merge_start is None:
        f.update(t)
        t = round(t + 0.01, 2)
    assert abs(f.merge_start - touch) <= 0.01
    t0 = f.merge_start
    pa, _ = f.own_reference(0, t0)
    pb, _ = f.own_reference(1, t0)
    merged = f._merges[0]
    np.testing.assert_allclose(merged.centre, (16 * pa + 4 * pb) / 20)  # areas 16 pi and 4 pi
    assert math.isclose(merged.shape.a, math.sqrt(16 + 4))  # equal total area


def test_merged_reference_is_continuous_and_its_velocity_is_its_derivative():
    sc = parse_scenario(TWO_GROUPS, "two.yaml")
    f = Formations(sc)
    times = np.round(np.arange(0.0, 20.0, 0.01), 2)
    track = []
    for t in times:
        f.update(t)
        track.append([f.reference(g, t) for g in (0, 1)] + [f.shape(1, t).a])
    p = np.array([[tr[g][0] for g in (0, 1)] for tr in track])  # (T, 2, 2)
    v = np.array([[tr[g][1] for g in (0, 1)] for tr in track])
    radius_b = np.array([tr[2] for tr in track])
    assert np.max(np.abs(np.diff(p, axis=0))) < 0.05  # no jump (speeds below 5 m/s)
    fd = (p[2:] - p[:-2]) / 0.02
    np.testing.assert_allclose(fd, v[1:-1], atol=0.02)
    assert np.max(np.abs(np.diff(radius_b))) < 0.02
    end = f.merge_start + 2.0 + 0.01
    k = int(np.argmin(np.abs(times - end)))
    np.testing.assert_allclose(p[k, 0], p[k, 1])  # after the blend: one reference
    np.testing.assert_allclose(v[k, 0], [1.0, 0.0])


@pytest.mark.parametrize("mode", ["vanish", "inert"])
def test_failed_robots_stop_being_controlled_and_sensed(mode):
    sc = parse_scenario(LOSS.replace("MODE", mode), "loss.yaml")
    sim = Simulation(sc, dynamics="contact")
    result = sim.run()
    k = int(np.argmin(np.abs(result.times - 1.0)))
    assert result.active[k].tolist() == [False] * 3 + [True] * 6
    assert result.metrics["live_robots"][k] == 6
    geoms = sim.index.robot_geom[:3]
    if mode == "vanish":
        assert np.all(sim.model.geom_contype[geoms] == 0) and np.all(sim.model.geom_conaffinity[geoms] == 0)
        later = result.times > 0.55
        np.testing.assert_array_equal(result.velocities[later][:, :3], 0.0)  # at rest, no forces
    else:
        assert result.inert[k, :3].all()
        assert np.all(sim.model.geom_contype[geoms] == 1)  # still bodies


def test_inert_body_is_damped_not_driven():
    sc = parse_scenario(LOSS.replace("MODE", "inert").replace("speed_max: 0.3", "speed_max: 2.0"), "l.yaml")
    result = Simulation(sc, dynamics="ideal").run()
    speed = np.linalg.norm(result.velocities[:, 0], axis=1)
    t = result.times
    k0, k1 = np.argmin(np.abs(t - 0.6)), np.argmin(np.abs(t - 1.6))
    # v' = -c v with c = 1 /s and nothing else: one second later the speed is e^-1 of what it was
    assert math.isclose(speed[k1] / speed[k0], math.exp(-1.0), rel_tol=0.01)


def _hex(spacing, radius):
    pts = []
    for row in range(-20, 21):
        for col in range(-20, 21):
            x, y = (col + 0.5 * (row % 2)) * spacing, row * spacing * math.sqrt(3) / 2
            if math.hypot(x, y) <= radius:
                pts.append((x, y))
    return np.array(pts)


def test_adaptive_range_targets_the_spacing_that_fills_the_region():
    params = replace(ctl.ControllerParams(), range_mode="adaptive", range_factor=1.0, sensing_horizon=4.0)
    shape = regions.circle(10.0)
    p = _hex(1.5, 9.5)
    target = ctl.adaptive_ranges(params, p, [(np.ones(len(p), bool), shape, np.zeros(2))])
    interior = np.linalg.norm(p, axis=1) < 5.0
    np.testing.assert_allclose(target[interior], 1.5, rtol=0.1)  # the lattice's own spacing
    # Remove two thirds at random: the survivors' estimate grows by about sqrt(3).
    keep = np.random.default_rng(0).permutation(len(p))[: len(p) // 3]
    thinned = ctl.adaptive_ranges(params, p[keep], [(np.ones(len(keep), bool), shape, np.zeros(2))])
    assert 1.5 < np.median(thinned[interior[keep]]) / 1.5 < 2.0  # sqrt(3) = 1.73


def test_adaptive_range_at_the_rim_uses_the_part_of_the_sensing_disc_inside_the_region():
    # A robot on the rim senses a disc of radius h that the region cuts nearly in half. Its density
    # estimate is n_i / A_i with A_i = |disc(p_i, h) & region| (the lens of two circles, here in closed
    # form) and n_i the robots within h that lie in the region; the target is
    # kappa sqrt(2 A_i / (sqrt(3) n_i)). "In the region" counts the boundary band of 5% of the radius.
    kappa, h, radius = 1.2, 4.0, 10.0
    params = replace(ctl.ControllerParams(), range_mode="adaptive", range_factor=kappa, sensing_horizon=h,
                     range_min=0.1)
    p = _hex(1.5, 10.0)
    target = ctl.adaptive_ranges(params, p, [(np.ones(len(p), bool), regions.circle(radius), np.zeros(2))])
    grown = radius * (1 + ctl.DENSITY_TOLERANCE)
    r = np.linalg.norm(p, axis=1)
    rim = np.flatnonzero(r > radius - 0.8)
    assert len(rim) > 10
    for i in rim:
        d = np.linalg.norm(p - p[i], axis=1)
        n_i = int(np.sum((d <= h) & (r <= grown)))
        area = lens_area(h, grown, float(r[i]))
        assert 0.3 * math.pi * h * h < area < 0.7 * math.pi * h * h  # the disc is cut substantially
        expected = kappa * math.sqrt(2 * area / (math.sqrt(3) * n_i))
        # the area is estimated from 256 points of the disc: within 3%
        assert target[i] == pytest.approx(expected, rel=0.03)
    # a robot outside the region whose disc misses it entirely falls back to the horizon
    far = ctl.adaptive_ranges(params, np.array([[30.0, 0.0], [31.0, 0.0]]),
                              [(np.ones(2, bool), regions.circle(radius), np.zeros(2))])
    np.testing.assert_array_equal(far, h)


def test_boundary_image_pushes_a_robot_inward_only_near_the_boundary():
    params = ctl.ControllerParams()
    shape = regions.circle(5.0)
    rel = np.array([[4.5, 0.0], [0.0, 2.0], [6.0, 0.0]])
    push = ctl.boundary_image_push(params, shape, rel, np.full(3, 1.5), np.full(3, params.apf_c))
    # 0.5 m from the boundary, the image boundary_image_factor x 0.5 m away (within 1.5 m):
    # eq. (9)-(12) push 2 k_q c / r^3 towards the centre
    r = params.boundary_image_factor * 0.5
    np.testing.assert_allclose(push[0], [-2 * params.k_q * params.apf_c / r**3, 0.0])
    np.testing.assert_array_equal(push[1:], 0.0)  # far from the boundary; outside (region term's job)


def test_fixed_mode_ignores_range_state_and_matches_an_all_default_state():
    rng = np.random.default_rng(1)
    p, v = rng.uniform(-4, 4, (20, 2)), rng.uniform(-1, 1, (20, 2))
    params = ctl.ControllerParams(range_mode="fixed")
    centres = ctl.rbf_centres(params)
    obs = ctl.Observation(p, v, np.zeros(2), np.array([1.0, 0.0]), regions.circle(3.0), np.ones(20, bool))
    a, _ = ctl.step(params, ctl.ControllerState(np.zeros((20, len(centres), 2))), obs, 0.01)
    b, _ = ctl.step(params, ctl.initial_state(params, 20)._replace(ranges=np.full(20, 9.0)), obs, 0.01)  # noqa: E501
    np.testing.assert_array_equal(a.u, b.u)


def test_inert_bodies_are_repelled_as_obstacles_but_are_not_neighbours():
    params = ctl.ControllerParams()
    p = np.array([[0.0, 0.0], [0.5, 0.0]])
    v = np.array([[0.0, 0.0], [3.0, 0.0]])
    obs = ctl.Observation(p, v, np.zeros(2), np.zeros(2), regions.circle(5.0), np.array([True, False]),
                          obstacle=np.array([False, True]))
    out, _ = ctl.step(params, ctl.initial_state(params, 2), obs, 0.01)
    assert out.degree[0] == 0  # no consensus with the dead body's velocity
    # eq. (9)-(12) away from the body (2 k_q c / r^3 = 128 m/s^2 at 0.5 m), bounded by apf_accel_max
    np.testing.assert_allclose(out.u[0], [-min(2 * params.k_q * params.apf_c / 0.5**3, params.apf_accel_max), 0.0])  # noqa: E501


def test_expected_spacing():
    assert math.isclose(regions.expected_spacing(math.sqrt(3) / 2 * 4.0 * 10, 10), 2.0)


DENSITY_CHECKS = ("density_ratio", "merge_density_change")  # merging's Voronoi-cell density checks


@pytest.fixture(scope="module", params=["contact", "ideal"])
def merging_run(request):
    return run_scenario(load_scenario(ROOT / "scenarios" / "merging.yaml"), dynamics=request.param)


@pytest.mark.slow
def test_merging_reproduces_paper_figure_3(merging_run):
    # seed 0: filled circles before and after, B as dense as A, the density kept across the
    # merge, the meeting time, no contact
    assert merging_run.status == "completed", merging_run.message
    assert [c.expectation.text for c in merging_run.checks if c.verdict == "FAIL"] == []


@pytest.mark.slow
def test_merging_keeps_the_density_across_the_merge(merging_run):
    # Over seeds 0-2, not one seed. With the k = 6 density these checks failed on most seeds
    # (it read the outer rows' share, not the density: README, Merging); the Voronoi cells read
    # B over A 0.98-1.13 and the change -0.01 to +0.02 over seeds 0-19, far inside the bounds.
    dynamics = merging_run.scenario.simulation.dynamics
    runs = [merging_run] + [run_scenario(load_scenario(ROOT / "scenarios" / "merging.yaml"),
                                         dynamics=dynamics, seed=seed) for seed in (1, 2)]
    for run in runs:
        failed = [c.expectation.text for c in run.checks if c.verdict == "FAIL"]
        assert [t for t in failed if t.startswith(DENSITY_CHECKS)] == [], run.scenario.seed


@pytest.mark.slow
@pytest.mark.parametrize("dynamics, mode", [("contact", "inert"), ("ideal", "vanish")])
def test_robot_loss_survivors_refill_the_circle_better_than_with_a_fixed_range(dynamics, mode):
    path = ROOT / "scenarios" / "robot_loss.yaml"
    adaptive = run_scenario(load_scenario(path, {"events.0.fail.mode": mode}), dynamics=dynamics)
    # the fixed range at the one law's 2 m/s shape bound diverges at 0.84 s (seed 0: an isolated
    # robot coming in diagonally meets the paper's f_i runaway); it is compared at 1.5 m/s
    fixed = run_scenario(load_scenario(path, {"events.0.fail.mode": mode, "controller.range_mode": "fixed",
                                              "controller.shape_speed_max": "1.5"}), dynamics=dynamics)
    assert fixed.status == "completed", fixed.message
    assert adaptive.status == "completed", adaptive.message
    # the scenario's own checks at t = 30 s: >= 95% inside, mean rho^2 in 0.42-0.58, rim share
    # <= 0.30, largest contained empty circle <= 1.8 spacings, empty area <= 0.05; and no survivor
    # trapped outside at the end
    assert [c.expectation.text for c in adaptive.checks if c.verdict == "FAIL"] == []
    k = int(np.argmin(np.abs(adaptive.times - 30.0)))
    assert abs(adaptive.metrics["mean_sq_radius"][k] - 0.5) < abs(fixed.metrics["mean_sq_radius"][k] - 0.5)
    assert adaptive.metrics["empty_circle"][k] < fixed.metrics["empty_circle"][k]

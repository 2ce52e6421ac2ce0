"""The compiled control step (swarm_mj.law.paper_compiled) against the readable reference
(swarm_mj.law.paper).

Closeness is max |a - b| / max(max |b|, 1e-300) over a whole output array (b the reference): the
two differ only in summation order, so every array agrees to 1e-12 of its largest entry.
"""

from __future__ import annotations

import itertools
import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from chase import chase

from swarm_mj.geometry import regions
from swarm_mj.law import paper as ctl
from swarm_mj.law import paper_compiled as compiled
from swarm_mj.law.envelope import Envelope
from swarm_mj.plant.forces import Plant
from swarm_mj.run.loop import Simulation
from swarm_mj.scenario.load import load_scenario
from swarm_mj.scenario.registry import scenario_path

TOL = 1e-12
SPEEDS = Path(__file__).resolve().parents[2] / "scenarios" / "speeds"
FIELDS = ("u", "e_s", "f_hat", "degree", "ranges", "weight_norm_sq")


def _relative(a: np.ndarray, b: np.ndarray) -> float:
    assert a.shape == b.shape
    return float(np.max(np.abs(a - b), initial=0.0) / max(np.max(np.abs(b), initial=0.0), 1e-300))


def _copy_state(state: ctl.ControllerState) -> ctl.ControllerState:
    ranges = None if state.ranges is None else state.ranges.copy()
    return ctl.ControllerState(state.weights.copy(), ranges)


def _assert_same_step(params, state, obs, dt=0.01):
    """Both steps from the same inputs; returns the reference's output."""
    ref_out, ref_state = ctl.step(params, _copy_state(state), obs, dt)
    out, new_state = compiled.step(params, _copy_state(state), obs, dt)
    for name in FIELDS:
        assert _relative(getattr(out, name), getattr(ref_out, name)) <= TOL, name
    assert _relative(new_state.weights, ref_state.weights) <= TOL
    assert _relative(new_state.ranges, ref_state.ranges) <= TOL
    pairs = set(zip(*(a.tolist() for a in out.pairs), strict=True))
    assert len(pairs) == len(out.pairs[0])  # each pair once
    assert pairs == set(zip(*(a.tolist() for a in ref_out.pairs), strict=True))
    assert all(i < j for i, j in pairs)
    return ref_out


# --- inputs captured from real runs ----------------------------------------------------------------


def _capture(name: str, overrides: dict[str, str], duration: float, every: int):
    """Run a shipped scenario briefly (reference step) and keep every ``every``-th step's inputs."""
    sim = Simulation(load_scenario(scenario_path(name), overrides), duration=duration, step="numpy")
    captured = []
    calls = 0

    def recording(params, state, obs, dt, *, in_place=False):
        nonlocal calls
        calls += 1
        if calls % every == 0:
            snap = ctl.Observation(*(x.copy() if isinstance(x, np.ndarray) else x for x in obs))
            captured.append((params, _copy_state(state), snap, dt))
        return ctl.step(params, state, obs, dt, in_place=in_place)

    sim.controller.step_fn = recording
    result = sim.run()
    assert result.status == "completed"
    return captured


@pytest.fixture(scope="module")
def captured():
    # narrow_space: 100 robots coming in; merging: two groups with their own regions; robot_loss
    # with an early inert failure: inactive robots that stay as bodies (obstacles)
    return {
        "narrow_space": _capture("narrow_space", {}, 1.5, 30),
        "merging": _capture("merging", {}, 1.5, 30),
        "robot_loss": _capture("robot_loss", {"events.0.fail.time": "0.5",
                                              "events.0.fail.mode": "inert"}, 1.5, 30),
        # the earlier default grid, 3 x 3 x 7 x 7 = 441 centres: neighbour and tracking axes of
        # different lengths, which the default's 3 x 3 x 3 x 3 cannot tell apart
        "narrow_space_441": _capture("narrow_space", {"controller.rbf_tracking_levels": "[-9,-6,-3,0,3,6,9]"},
                                     1.5, 30),
        # moving at 5 m/s along y: the actuator envelope's governor and growth gain at work
        "speeds_y5": _capture(str(SPEEDS / "y5.yaml"), {}, 1.5, 30),
    }


@pytest.mark.parametrize("name", ["narrow_space", "merging", "robot_loss", "narrow_space_441", "speeds_y5"])
def test_compiled_step_matches_the_reference_on_captured_inputs(captured, name):
    steps = captured[name]
    assert len(steps) >= 4
    if name == "narrow_space_441":
        assert all(state.weights.shape == (100, 441, 2) for _, state, _, _ in steps)
    for params, state, obs, dt in steps:
        out = _assert_same_step(params, state, obs, dt)
        assert len(out.pairs[0]) > 0  # the robots do sense one another
    if name == "merging":
        assert all(len(np.unique(obs.group)) == 2 for _, _, obs, _ in steps)
    if name == "speeds_y5":  # the envelope changes these steps' forces
        params, state, obs, dt = steps[1]
        assert obs.envelope is not None and len(obs.envelope.terms) == 6
        plain, _ = ctl.step(replace(params, envelope=False), _copy_state(state), obs, dt)
        governed, _ = ctl.step(params, _copy_state(state), obs, dt)
        assert np.sum(np.abs(plain.u - governed.u) > 0.1) >= 5
    if name == "robot_loss":
        late = [obs for _, _, obs, _ in steps if not obs.active.all()]
        assert late and all(obs.obstacle is not None and obs.obstacle.sum() > 0 for obs in late)


def test_a_crowd_in_contact(captured):
    # bodies in contact, made from a captured step (the captured runs need not touch in 1.5 s):
    # every other robot 0.028 m from its neighbour, inside min_distance (0.05 m), where r is clamped
    params, state, obs, dt = captured["narrow_space"][-1]
    p = obs.positions.copy()
    p[1::2] = p[0::2][: len(p[1::2])] + 0.02  # pairs closer than min_distance (0.05 m)
    out = _assert_same_step(params, state, obs._replace(positions=p), dt)
    assert np.max(out.degree) >= 1


def test_compiled_step_is_pure_unless_in_place(captured):
    params, state, obs, dt = captured["robot_loss"][-1]
    before = _copy_state(state)
    out, new = compiled.step(params, state, obs, dt)
    np.testing.assert_array_equal(state.weights, before.weights)
    np.testing.assert_array_equal(state.ranges, before.ranges)
    assert not np.shares_memory(new.weights, state.weights)
    # inactive robots keep their weights and ranges
    off = ~obs.active
    np.testing.assert_array_equal(new.weights[off], state.weights[off])
    np.testing.assert_array_equal(new.ranges[off], state.ranges[off])
    assert np.all(out.u[off] == 0.0) and np.all(out.ranges[off] == 0.0)
    out2, new2 = compiled.step(params, state, obs, dt, in_place=True)
    assert new2.weights is state.weights
    np.testing.assert_array_equal(new2.weights, new.weights)
    np.testing.assert_array_equal(out2.u, out.u)


# --- every mode on small synthetic swarms -------------------------------------------------------------


def _synthetic(rng, n=24, groups=1, inactive=0, obstacles=0):
    p = rng.uniform(-5.0, 5.0, (n, 2))
    v = rng.normal(size=(n, 2))
    active = np.ones(n, bool)
    obstacle = np.zeros(n, bool)
    active[:inactive] = False
    obstacle[:obstacles] = True
    ring = regions.Shape(a=4.5, b=3.0, a_in=1.0, b_in=0.7, angle=0.6)
    # the paper's declared growth against actuators of 1.5 m/s^2: at these speeds (|v| ~ 1 m/s)
    # the governor cuts some robots' offsets and the growth gain is of the order of k_v
    envelope = Envelope(Plant("paper", {}, "paper", {}, np.ones(1)).declared_bound(), 1.5)
    if groups == 1:
        obs = ctl.Observation(p, v, np.array([0.4, -0.2]), np.array([0.5, 0.1]), ring, active,
                              obstacle=obstacle if obstacles else None, envelope=envelope)
    else:
        group = (np.arange(n) % 2).astype(np.int64)
        obs = ctl.Observation(p, v, np.array([[0.4, -0.2], [-1.0, 1.0]]),
                              np.array([[0.5, 0.1], [-0.3, 0.0]]),
                              (ring, regions.ellipse(3.0, 2.0, -0.3)), active, group=group,
                              obstacle=obstacle if obstacles else None, envelope=envelope)
    return obs


MODES = list(itertools.product(["fixed", "adaptive"], ["velocity", "force"], ["velocity", "force"],
                               [0.0, 0.3], [True, False], [True, False], [True, False],
                               ["paper", "unit_gradient"]))


@pytest.mark.parametrize("groups,inactive,obstacles", [(1, 0, 0), (2, 5, 3)])
def test_every_mode_matches_the_reference(groups, inactive, obstacles):
    rng = np.random.default_rng(13)
    obs = _synthetic(rng, groups=groups, inactive=inactive, obstacles=obstacles)
    for k, (range_mode, shape_mode, apf_mode, taper, images, scales, yields, scale) in enumerate(MODES):
        # network on and off, bounded and unbounded force-mode shape term: alternating, so that each
        # meets every other switch in both settings
        params = ctl.ControllerParams(range_mode=range_mode, shape_mode=shape_mode, apf_mode=apf_mode,
                                      apf_taper=taper, boundary_images=images, apf_scales_with_range=scales,
                                      apf_outside_yields=yields, objective_scale=scale, network=k % 3 != 0,
                                      shape_accel_max=(4.0, np.inf)[k % 5 == 0],
                                      apf_yield_clearance=(0.4, 0.0, 1.5)[k % 7 % 3],
                                      envelope=k % 2 == 0)
        state = ctl.initial_state(params, len(obs.positions))
        weights = rng.normal(scale=0.2, size=state.weights.shape)
        state = ctl.ControllerState(weights, rng.uniform(0.6, 3.0, len(obs.positions)))
        _assert_same_step(params, state, obs)


def test_the_yield_clearance_is_exercised_between_its_two_distances():
    # the synthetic swarm has robots outside its regions whose nearest sensed neighbour lies in
    # (c_y, 2 c_y), where the weight is neither 0 nor 1: there the two steps must agree too
    obs = _synthetic(np.random.default_rng(13))
    params = ctl.ControllerParams(range_mode="fixed", apf_yield_clearance=1.5, detection_range=3.0)
    rel = obs.positions - obs.ref_position
    outside = ~regions.inside(obs.shape, rel, 0.0)
    d = np.linalg.norm(obs.positions[:, None] - obs.positions[None], axis=2) + np.diag(np.full(24, np.inf))
    nearest = d.min(axis=1)
    between = outside & (nearest > 1.5) & (nearest < 3.0)
    assert between.sum() >= 2
    _assert_same_step(params, ctl.initial_state(params, 24), obs)


@pytest.mark.parametrize("range_mode", ["fixed", "adaptive"])
def test_a_robot_coming_in_keeps_its_distance_on_either_step(range_mode):
    params = replace(ctl.ControllerParams(), network=False, range_mode=range_mode)
    closest = chase(params, compiled.step)
    assert closest > 0.6
    assert abs(closest - chase(params, ctl.step)) < 1e-9


@pytest.mark.parametrize("n", [0, 1, 2])
def test_tiny_swarms(n):
    rng = np.random.default_rng(n)
    obs = _synthetic(rng, n=max(n, 1))
    obs = obs._replace(positions=obs.positions[:n], velocities=obs.velocities[:n], active=obs.active[:n])
    params = ctl.ControllerParams()
    _assert_same_step(params, ctl.initial_state(params, n), obs)
    nobody = obs._replace(active=np.zeros(n, bool))
    _assert_same_step(params, ctl.initial_state(params, n), nobody)


def test_the_grid_finds_every_pair_in_a_spread_swarm():
    # far-flung robots (one at 10 km) widen the cells; nothing may be missed, nothing counted twice
    rng = np.random.default_rng(4)
    obs = _synthetic(rng, n=300)
    p = obs.positions * 3.0
    p[0] = [1e4, -1e4]
    obs = obs._replace(positions=p)
    for params in (ctl.ControllerParams(), ctl.ControllerParams(range_mode="fixed")):
        _assert_same_step(params, ctl.initial_state(params, len(p)), obs)


def test_state_without_ranges_and_float32_weights():
    rng = np.random.default_rng(2)
    obs = _synthetic(rng)
    params = ctl.ControllerParams()
    state = ctl.initial_state(params, len(obs.positions))
    _assert_same_step(params, ctl.ControllerState(state.weights, None), obs)
    w32 = ctl.ControllerState(state.weights.astype(np.float32), state.ranges)  # the reference's path
    a, _ = compiled.step(params, w32, obs, 0.01)
    b, _ = ctl.step(params, w32, obs, 0.01)
    np.testing.assert_array_equal(a.u, b.u)


def test_disc_points_on_the_region_boundary_are_decided_as_the_reference_decides():
    # the area estimate tests each sensing-disc point in a cheaper squared form and goes point by
    # point (the reference's test) for points within 1e-9 of a limit: put one point of each robot's
    # disc on the grown outer boundary or on the shrunk hole's, where the two forms could disagree
    params = ctl.ControllerParams()
    h, tol = params.sensing_horizon, ctl.DENSITY_TOLERANCE
    ring = regions.Shape(a=9.0, b=6.0, a_in=4.0, b_in=2.5, angle=0.6)
    ref = np.array([0.4, -0.2])
    rot = np.array([[np.cos(ring.angle), -np.sin(ring.angle)], [np.sin(ring.angle), np.cos(ring.angle)]])
    rows, levels = [], []
    for j, theta in enumerate(np.linspace(0.0, 2.0 * np.pi, 12, endpoint=False)):
        outer = j % 2 == 0
        a, b, limit = (ring.a, ring.b, 1.0 + tol) if outer else (ring.a_in, ring.b_in, 1.0 - tol)
        edge = ref + rot @ (limit * np.array([a * np.cos(theta), b * np.sin(theta)]))
        k = (37 * j) % len(regions.UNIT_DISC)
        rows.append(edge - h * regions.UNIT_DISC[k])  # so that disc point k lies on the edge
        q = rot.T @ (rows[-1] + h * regions.UNIT_DISC[k] - ref)
        levels.append(abs(np.hypot(q[0] / a, q[1] / b) - limit))
    assert max(levels) < 1e-9  # within the sliver where the exact test decides
    p = np.array(rows)
    obs = ctl.Observation(p, np.zeros_like(p), ref, np.zeros(2), ring, np.ones(len(p), bool))
    state = ctl.ControllerState(ctl.initial_state(params, len(p)).weights, np.full(len(p), 1.2))
    _assert_same_step(params, state, obs)


@pytest.mark.parametrize("range_mode", ["adaptive", "fixed"])
def test_a_crowd_that_outgrows_the_neighbour_lists_steps_as_the_reference(range_mode):
    # pass 1 keeps each robot's neighbours in lists of room 16 N + 64; 60 robots within 1.5 m of
    # one another all sense all (3,540 entries): the step grows the lists and takes pass 1 again
    params = ctl.ControllerParams(range_mode=range_mode)
    rng = np.random.default_rng(4)
    n = 60
    p = rng.uniform(-0.5, 0.5, (n, 2))
    v = rng.normal(0.0, 0.5, (n, 2))
    obs = ctl.Observation(p, v, np.zeros(2), np.zeros(2), regions.circle(4.0), np.ones(n, bool))
    state = ctl.ControllerState(ctl.initial_state(params, n).weights, np.full(n, 1.9))
    out = _assert_same_step(params, state, obs)
    assert np.all(out.degree == n - 1) and len(out.pairs[0]) == n * (n - 1) // 2
    assert n * (n - 1) > 16 * n + 64  # more than the lists' first room
    nb, tr = len(params.rbf_neighbor_levels), len(params.rbf_tracking_levels)
    assert len(compiled._workspace(n, 1, max(nb, tr), nb * nb * tr * tr).sensed) >= n * (n - 1)  # grown


def test_boundary_images_at_the_edge_of_a_robots_range_push_as_the_reference_pushes():
    # a robot's mirror image pushes when boundary_image_factor * gap <= d_i; the compiled step
    # rules most robots out from squared levels first, with a slack: put images a hair (1e-13 of
    # d_i) inside and outside each robot's range, where only the exact test can decide, and robots
    # far inside and outside the region, which the cheap test rules out
    params = ctl.ControllerParams()
    for shape in (regions.Shape(a=9.0, b=6.0, angle=0.6), regions.circle(7.0)):
        ref = np.array([0.4, -0.2])
        rng = np.random.default_rng(5)
        rel = []
        while len(rel) < 24:  # 2.5 m apart: no robot senses another, each push is the image's own
            q = rng.uniform(-9.0, 9.0, 2)
            if all(np.hypot(*(q - o)) > 2.5 for o in rel):
                rel.append(q)
        rel = np.array(rel)
        rho, _ = regions.normalized_level(shape, rel)
        dist = np.hypot(rel[:, 0], rel[:, 1])
        reach = params.boundary_image_factor * (1.0 - rho) * dist / rho  # to the image, m
        edge = (reach > 0.3) & (reach < params.sensing_horizon)
        assert edge.sum() >= 6 and (~edge).sum() >= 4
        side = np.where(np.arange(len(rel)) % 2 == 0, 1.0 + 1e-13, 1.0 - 1e-13)
        ranges = np.where(edge, reach * side, 2.0)
        p = rel + ref
        obs = ctl.Observation(p, np.zeros_like(p), ref, np.zeros(2), shape, np.ones(len(p), bool))
        state = ctl.ControllerState(ctl.initial_state(params, len(p)).weights, ranges)
        _assert_same_step(params, state, obs)


_LOADS_IN_LOOP = """
import json, sys
from numba.core.dispatcher import Dispatcher
from swarm_mj.geometry import kernels as geometry_kernels
from swarm_mj.law import paper_kernels
from swarm_mj.metrics import kernels as metric_kernels
from swarm_mj.plant import kernels as plant_kernels
from swarm_mj.scenario.load import load_scenario
from swarm_mj.scenario.registry import scenario_path
from swarm_mj.run.loop import Simulation
kernels = [k for module in (geometry_kernels, paper_kernels, metric_kernels, plant_kernels)
           for k in vars(module).values()
           if isinstance(k, Dispatcher)]
found = []
for step in ("compiled", "deferred"):
    for name, overrides in json.loads(sys.argv[1]):
        sim = Simulation(load_scenario(scenario_path(name), overrides), duration=0.06, step=step)
        before = [len(k.signatures) for k in kernels]
        status = sim.run().status
        found.append([name, step, status, [len(k.signatures) - b for k, b in zip(kernels, before)]])
print(json.dumps(found))
"""


def test_the_step_loop_loads_no_kernel_of_its_own():
    # PaperController.reset warms the control step's kernels up (compiled.warm_up), Simulation the
    # plant's and the metrics' (coverage's read-only grids included), for the argument types the
    # loop passes: a kernel loaded (or compiled) inside the loop would count in the run's CPU time.
    # Every kernel of the three modules, in a fresh process, where nothing else has loaded them yet
    import subprocess
    import sys

    cases = [["narrow_space", {}],
             ["robot_loss", {"events.0.fail.time": "0.02", "events.0.fail.mode": "inert"}],  # bodies
             ["merging", {}]]  # several groups
    done = subprocess.run([sys.executable, "-c", _LOADS_IN_LOOP, json.dumps(cases)], capture_output=True,
                          text=True, check=True, timeout=300)
    found = json.loads(done.stdout)
    assert len(found) == 6
    for name, step, status, loaded in found:
        assert status == "completed", (name, step)
        assert not any(loaded), (name, step, loaded)


# --- the gradients against finite differences of the potentials -------------------------------------


def _central_difference(f, p, h=1e-6):
    grad = np.zeros_like(p)
    for k in range(2):
        e = np.zeros(2)
        e[k] = h
        grad[k] = (f(p + e) - f(p - e)) / (2 * h)
    return grad


def test_apf_push_is_minus_k_q_grad_psi():
    # fixed range, the APF as a force, no network, at rest inside a big region: u_i = -k_q grad Psi_i
    # with Psi_i = sum_j c / ||p_i - p_j||^2 over j within d (eq. 9-12)
    params = ctl.ControllerParams(range_mode="fixed", apf_mode="force", network=False, k_v=0.0)
    p = np.array([[0.0, 0.0], [0.9, 0.3], [-0.4, 1.0], [0.2, -0.7], [5.0, 5.0]])
    obs = ctl.Observation(p, np.zeros_like(p), np.zeros(2), np.zeros(2), regions.circle(50.0),
                          np.ones(len(p), bool))
    out, _ = compiled.step(params, ctl.initial_state(params, len(p)), obs, 0.01)
    d = params.detection_range
    for i in range(4):
        others = np.delete(p, i, axis=0)

        def psi(q, others=others):
            r2 = np.sum((others - q) ** 2, axis=1)
            return np.sum(np.where(r2 <= d * d, params.apf_c / r2, 0.0))

        np.testing.assert_allclose(out.u[i], -params.k_q * _central_difference(psi, p[i]), rtol=1e-6)
    assert np.all(out.u[4] == 0.0)


@pytest.mark.parametrize("scale", ["paper", "unit_gradient"])
def test_shape_term_is_minus_k_g_grad_g(scale):
    # the region term as a force, unbounded, alone: u_i = -k_g grad G_i (eq. 5-7), G from regions
    params = ctl.ControllerParams(shape_mode="force", shape_accel_max=np.inf, network=False, k_v=0.0,
                                  k_q=0.0, range_mode="fixed", apf_mode="force", objective_scale=scale)
    ring = regions.Shape(a=4.0, b=2.5, a_in=1.2, b_in=0.8, angle=0.7)
    ref = np.array([1.0, -2.0])
    p = ref + np.array([[6.0, 1.0], [-2.0, 4.5], [0.1, 0.2], [0.3, -0.1], [1.0, 0.5]])
    obs = ctl.Observation(p, np.zeros_like(p), ref, np.zeros(2), ring, np.ones(len(p), bool))
    out, _ = compiled.step(params, ctl.initial_state(params, len(p)), obs, 0.01)
    for i in range(len(p)):
        def g(q):
            return regions.potential(ring, (q - ref)[None, :], scale)[0]

        expected = -params.k_g * _central_difference(g, p[i])
        np.testing.assert_allclose(out.u[i], expected, rtol=1e-6, atol=1e-7)
    assert np.abs(out.u[:4]).max() > 0.1  # robots outside and in the hole are pulled


# --- closed loop ---------------------------------------------------------------------------------------


def test_a_run_is_the_same_with_either_step(small):
    sc = replace(small, robots=replace(small.robots, count=4))
    runs = {step: Simulation(sc, duration=2.0, step=step).run() for step in ("numpy", "compiled")}
    a, b = runs["numpy"], runs["compiled"]
    assert a.status == b.status == "completed"
    assert len(a.times) == len(b.times) == 201
    assert np.max(np.abs(a.positions - b.positions)) <= 1e-9
    assert np.max(np.abs(a.positions[-1] - a.positions[0])) > 0.5  # the robots did move


def test_inconsistent_inputs_are_refused_not_read_out_of_bounds():
    rng = np.random.default_rng(3)
    obs = _synthetic(rng, groups=2)
    params = ctl.ControllerParams()
    state = ctl.initial_state(params, len(obs.positions))
    with pytest.raises(IndexError, match="group index out of range"):
        compiled.step(params, state, obs._replace(group=obs.group + 1), 0.01)
    with pytest.raises(ValueError, match="inconsistent shapes"):
        compiled.step(params, state, obs._replace(velocities=obs.velocities[:-1]), 0.01)
    with pytest.raises(ValueError, match="inconsistent shapes"):
        compiled.step(params, ctl.initial_state(params, 3), obs, 0.01)


def test_a_bad_step_name_is_refused():
    from swarm_mj import types
    from swarm_mj.cli import parser as cli
    from swarm_mj.law import paper_controller as api

    assert cli.STEPS == types.STEPS
    with pytest.raises(ValueError, match="step 'fast': use one of compiled, numpy"):
        api.control_step("fast")  # type: ignore[arg-type]


def test_the_cli_offers_either_step(tmp_path, capsys):
    from swarm_mj.cli.commands import main

    for command in ("run", "compare", "sweep"):
        with pytest.raises(SystemExit):
            main([command, "--help"])
        assert "--step {compiled,numpy,deferred}" in capsys.readouterr().out
    with pytest.raises(SystemExit) as exit_info:
        main(["run", "smoke", "--step", "fast"])
    assert exit_info.value.code == 2
    assert "--step: invalid choice: 'fast'" in capsys.readouterr().err
    finals = {}
    for step in ("numpy", "compiled"):
        path = tmp_path / f"{step}.json"
        main(["run", "smoke", "--quiet", "--duration", "1", "--step", step, "--summary", str(path)])
        finals[step] = json.loads(path.read_text())["final_metrics"]
    assert finals["numpy"] == finals["compiled"]  # 6 digits after 1 s (they differ by about 1e-15)


def test_the_deferred_update_gives_the_same_run(small):
    # eq. (21)'s update on a worker thread: the same arithmetic, so the same trajectory, bit for bit
    sc = replace(small, robots=replace(small.robots, count=8))
    runs = {step: Simulation(sc, duration=1.0, step=step).run() for step in ("compiled", "deferred")}
    a, b = runs["compiled"], runs["deferred"]
    np.testing.assert_array_equal(a.positions, b.positions)
    np.testing.assert_array_equal(a.velocities, b.velocities)
    assert _relative(b.metrics["weight_norm"], a.metrics["weight_norm"]) <= TOL
    assert a.metrics["weight_norm"][-1] > 0


def test_deferred_steps_leave_the_weights_of_the_plain_step(captured):
    params, state, obs, dt = captured["merging"][-1]
    plain, deferred = _copy_state(state), _copy_state(state)
    for _ in range(3):
        out_a, plain = compiled.step(params, plain, obs, dt, in_place=True)
        out_b, deferred = compiled.step_deferred(params, deferred, obs, dt)
        for name in ("u", "e_s", "f_hat", "degree", "ranges"):
            np.testing.assert_array_equal(getattr(out_b, name), getattr(out_a, name))
        assert _relative(out_b.weight_norm_sq, out_a.weight_norm_sq) <= TOL
    compiled.wait()
    np.testing.assert_array_equal(deferred.weights, plain.weights)


def test_rerun_from_repeats_a_run_on_the_step_that_made_it(tmp_path, capsys):
    # a numpy-step run reproduces exactly only on the numpy step (the compiled one agrees to
    # rounding), so the summary names its step and rerun-from takes it; a bad step is one line
    from swarm_mj.cli.commands import main

    summary = tmp_path / "s.json"
    assert main(["run", "smoke", "--quiet", "--step", "numpy",
                 "--summary", str(summary)]) == 0
    doc = json.loads(summary.read_text())
    assert doc["step"] == "numpy"
    capsys.readouterr()
    assert main(["rerun-from", str(summary)]) == 0
    assert "1/1 runs reproduced exactly" in capsys.readouterr().out
    doc["step"] = "fast"
    summary.write_text(json.dumps(doc))
    assert main(["rerun-from", str(summary)]) == 2
    err = capsys.readouterr().err
    assert "step" in err and "fast" in err and len(err.strip().splitlines()) == 1

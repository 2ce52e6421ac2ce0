from __future__ import annotations

from dataclasses import replace

import mujoco
import numpy as np
import pytest

from swarm_mj import parse_scenario
from swarm_mj.law import paper as ctl
from swarm_mj.law.envelope import Envelope
from swarm_mj.plant.forces import Plant
from swarm_mj.run.loop import Simulation
from swarm_mj.world.initial import sample_initial_state


def _reference_run(sc):
    """Plain numpy semi-implicit Euler of eq. (1)-(2) under the same controller and plant forces."""
    start = sample_initial_state(sc)
    p, v = start.positions.copy(), start.velocities.copy()
    pl = sc.plant
    plant = Plant(pl.dynamics.model, pl.dynamics.params, pl.disturbance.model, pl.disturbance.params,
                  start.tau)
    params = sc.controller
    state = ctl.initial_state(params, len(p))
    sched = sc.schedule()
    dt, every = sc.simulation.timestep, round(sc.simulation.control_period / sc.simulation.timestep)
    m, limit = sc.robots.mass, sc.robots.force_limit
    v_r = np.asarray(sc.reference.velocity)
    inv_m = 1.0 / m
    force = np.zeros_like(p)
    # what the robots know of their actuators and of the plant's growth (the law's envelope)
    envelope = Envelope(plant.declared_bound(), limit / m)
    samples = []
    for k in range(round(sc.simulation.duration / dt)):
        t = k * dt
        if k % every == 0:
            samples.append(p.copy())
            obs = ctl.Observation(p.copy(), v.copy(), np.asarray(sc.reference.position) + v_r * t, v_r,
                                  sched.shape_at(t), np.ones(len(p), bool), envelope=envelope)
            out, state = ctl.step(params, state, obs, sc.simulation.control_period)
            force = np.clip(m * out.u, -limit, limit)
        a = (force + m * plant.accel(t, v)) * inv_m
        v = v + dt * a
        p = p + dt * v
    samples.append(p.copy())
    return np.array(samples)


def test_ideal_mujoco_run_equals_numpy_integration(small):
    sc = replace(small, simulation=replace(small.simulation, duration=1.5))
    result = Simulation(sc, dynamics="ideal").run()
    reference = _reference_run(sc)
    assert result.status == "completed"
    assert result.positions.shape == reference.shape
    assert np.max(np.abs(result.positions - reference)) < 1e-9
    assert np.max(np.abs(reference[-1] - reference[0])) > 0.5  # the robots did move


def _contacts_disabled(sim: Simulation) -> bool:
    return bool(sim.model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT)


def test_contact_and_ideal_agree_when_no_contact_can_occur(small):
    # the agreement means something only if the ideal run really has contacts off (and the contact
    # run on): test_ideal_mode_lets_overlapping_bodies_pass_through shows that they then differ
    contact_sim, ideal_sim = Simulation(small, dynamics="contact"), Simulation(small, dynamics="ideal")
    assert _contacts_disabled(ideal_sim) and not _contacts_disabled(contact_sim)
    contact, ideal = contact_sim.run(), ideal_sim.run()
    assert contact.metrics["robot_robot_contacts"].max() == 0
    assert np.max(np.abs(contact.positions - ideal.positions)) < 1e-9


def test_ideal_mode_lets_overlapping_bodies_pass_through(head_on_text):
    # Two bodies of radius 0.3 m placed 0.3 m apart (overlapping by 0.3 m), at rest, inside the region,
    # with no control and no plant forces: contacts push them apart, beyond 2 radii; with contacts
    # disabled nothing acts on them and they stay exactly where they are.
    sc = parse_scenario(head_on_text, "overlap.yaml")
    gaps = {}
    for dynamics in ("contact", "ideal"):
        sim = Simulation(sc, dynamics=dynamics, duration=0.5)
        assert _contacts_disabled(sim) == (dynamics == "ideal")
        sim.data.qpos[sim.index.qpos] = [[-0.15, 0.0], [0.15, 0.0]]
        sim.data.qvel[sim.index.dof] = 0.0
        mujoco.mj_forward(sim.model, sim.data)
        result = sim.run()
        assert result.status == "completed"
        gaps[dynamics] = np.linalg.norm(result.positions[:, 0] - result.positions[:, 1], axis=1)
        contacts = result.metrics["robot_robot_contacts"]
        assert (contacts.max() >= 1) if dynamics == "contact" else (contacts.max() == 0)
    assert gaps["contact"][-1] > 2 * 0.3
    np.testing.assert_allclose(gaps["ideal"], 0.3, atol=1e-12)


def test_contact_dynamics_keep_robots_apart(head_on_text):
    # Two robots driven head-on with no APF: contacts must stop them overlapping; ideal lets them pass.
    text = head_on_text
    sc = parse_scenario(text, "headon.yaml")
    contact = Simulation(sc, dynamics="contact").run()
    ideal = Simulation(sc, dynamics="ideal").run()
    assert contact.metrics["robot_robot_contacts"].max() >= 1
    # MuJoCo's soft contacts allow a little penetration, far less than a robot's size.
    assert contact.metrics["min_distance"].min() > 2 * 0.3 - 0.05
    assert ideal.metrics["min_distance"].min() < 0.3


def test_divergence_stops_the_run_and_keeps_what_was_recorded(small):
    # No control authority against the paper's f_i at high speed: the run must stop, not crash.
    sc = replace(small, robots=replace(small.robots, force_limit=0.01),
                 initial=replace(small.initial, speed_max=6.0),
                 simulation=replace(small.simulation, duration=20.0, speed_limit=30.0))
    result = Simulation(sc, dynamics="ideal").run()
    assert result.status == "diverged"
    assert "diverged at t=" in result.message and "robot(s)" in result.message
    assert len(result.times) > 1 and np.all(np.isfinite(result.positions))
    assert not result.passed


@pytest.mark.parametrize("warning", [mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_CONTACTFULL])
def test_a_mujoco_warning_mid_run_ends_it_at_the_next_control_step(small, warning):
    # MuJoCo counts its warnings in data.warning; the loop reads the counters every control step
    sim = Simulation(small, dynamics="ideal", duration=1.0)

    def probe(m, d):  # called before each mj_step: raise the counter once the run is under way
        if d.time >= 0.3:
            d.warning[int(warning)].number = 1

    sim.step_probe = probe
    result = sim.run()
    assert result.status == "diverged"
    assert "MuJoCo" in result.message
    assert 0.3 < float(result.message.split("t=")[1].split(" ")[0]) <= 0.3 + 0.011  # the next one
    assert result.times[-1] < 0.31


@pytest.mark.parametrize("dynamics", ["contact", "ideal"])
def test_same_seed_gives_identical_trajectories(small, dynamics):
    a = Simulation(small, dynamics=dynamics).run()
    b = Simulation(small, dynamics=dynamics).run()
    np.testing.assert_array_equal(a.positions, b.positions)
    c = Simulation(small, dynamics=dynamics, seed=7).run()
    assert not np.array_equal(a.positions, c.positions)



def test_harder_contacts_penetrate_less_and_friction_changes_the_model(head_on_text):
    soft = Simulation(parse_scenario(head_on_text + "contact: {solref: [0.05, 1.0]}", "soft.yaml")).run()
    hard = Simulation(parse_scenario(head_on_text + "contact: {solref: [0.004, 1.0]}", "hard.yaml")).run()
    overlap = lambda r: 0.6 - r.metrics["min_distance"].min()  # noqa: E731
    assert 0 < overlap(hard) < overlap(soft)
    assert hard.metrics["contact_force"].max() > 0
    rough = Simulation(parse_scenario(head_on_text + "contact: {friction: 0.8}", "rough.yaml"))
    geom = rough.model.geom("robot0/body")
    assert geom.condim[0] == 3 and geom.friction[0] == 0.8
    assert Simulation(parse_scenario(head_on_text, "plain.yaml")).model.geom("robot0/body").condim[0] == 1


@pytest.mark.parametrize("range_mode", ["fixed", "adaptive"])
def test_min_distance_metric_is_the_closest_pair_capped_at_its_range(range_mode):
    # the metric may come from the controller's neighbour pairs or its own search; either way it is
    # the true closest distance between live robots, capped at max(detection_range, 4 radius)
    sc = parse_scenario(f"""
robots: {{count: 16, radius: 0.2}}
initial: {{size: [8.0, 8.0], speed_max: 1.0, min_separation: 1.0}}
reference: {{velocity: [1.0, 0.0]}}
regions: [{{start: 0.0, shape: circle, radius: 2.0}}]
controller: {{range_mode: {range_mode}}}
simulation: {{duration: 1.5}}
""", "dense.yaml")
    result = Simulation(sc, dynamics="ideal").run()
    cap = max(sc.controller.detection_range, 4.0 * sc.robots.radius)
    below = 0
    for k in range(0, len(result.times), 7):
        p = result.positions[k]
        d = np.linalg.norm(p[:, None] - p[None], axis=2) + np.diag(np.full(len(p), np.inf))
        assert result.metrics["min_distance"][k] == pytest.approx(min(float(d.min()), cap), rel=1e-12)
        below += float(d.min()) < cap
    assert below > 0  # some pairs were within the range, so the minimum was really searched


def test_a_runaway_between_control_steps_stops_at_the_physics_step_that_crosses_the_limit(small):
    # Negative drag (f = +1000 v, 1/s) multiplies a speed by e^2 ~ 7.4 per 2 ms physics step: from
    # <= 1 m/s it passes the 30 m/s limit within 4 steps, inside the first 10 ms control period.
    # A guard that ran only every control step would first see it at t = 0.01 s, near 1e4 m/s.
    sc = replace(small, plant=replace(small.plant, dynamics=replace(small.plant.dynamics, model="linear_drag",
                                                                    params={"c": -1000.0})),
                 simulation=replace(small.simulation, speed_limit=30.0))
    result = Simulation(sc, dynamics="ideal").run()
    assert result.status == "diverged"
    t = float(result.message.split("t=")[1].split(" s")[0])
    assert 0 < t < sc.simulation.control_period  # stopped between control steps
    fastest = float(result.message.split("reached ")[1].split(" m/s")[0])
    assert 30.0 < fastest < 30.0 * 7.4 * 1.01  # the first step past the limit, not a later one
    assert list(result.times) == [0.0]  # what was recorded before is kept


def test_the_physics_step_guard_bounds_each_robots_speed_not_its_components(small):
    # 0.8 of the limit on each axis is 1.13 of it in norm: the guard of the physics step that
    # makes it ends the run there, not at the next control step (t = 0.31 s)
    limit = small.simulation.speed_limit
    sim = Simulation(small, dynamics="ideal", duration=1.0)
    dof = sim.index.dof[3]

    def probe(m, d):  # before each mj_step
        if 0.3035 <= d.time < 0.3045:
            d.qvel[dof] = 0.8 * limit

    sim.step_probe = probe
    result = sim.run()
    assert result.status == "diverged" and "robot(s) 3 " in result.message, result.message
    t = float(result.message.split("t=")[1].split(" s")[0])
    assert t == pytest.approx(0.306, abs=1e-9)  # the end of the physics step from 0.304 s
    assert result.times[-1] == pytest.approx(0.30)  # the samples before it are kept


def test_a_mujoco_fatal_error_ends_the_run_as_diverged(small, monkeypatch):
    import mujoco

    from swarm_mj.run import loop as sim_module

    calls = {"n": 0}
    step = mujoco.mj_step

    def failing_step(m, d):
        calls["n"] += 1
        if calls["n"] > 40:  # after 8 control periods
            raise mujoco.FatalError("mj_stackAlloc: out of memory")
        step(m, d)

    monkeypatch.setattr(sim_module.mujoco, "mj_step", failing_step)
    result = Simulation(small, dynamics="contact").run()
    assert result.status == "diverged" and "mj_stackAlloc" in result.message
    assert len(result.times) == 9 and np.all(np.isfinite(result.positions))
    assert not result.passed


# --- a sample period longer than the control period ----------------------------------------------


def test_a_sample_period_keeps_fewer_samples_of_the_same_run(head_on_text):
    # The physics and the law do not change: the kept samples are the same run's states at those
    # times; contacts are still tallied every physics step (the largest count and the mean force
    # over each kept interval), so a coarse run sees every contact a fine one sees.
    base = parse_scenario(head_on_text, "headon.yaml")
    coarse_sc = parse_scenario(head_on_text, "headon.yaml", {"simulation.sample_period": "0.05"})
    fine = Simulation(base, dynamics="contact").run()
    coarse = Simulation(coarse_sc, dynamics="contact").run()
    assert fine.status == coarse.status == "completed"
    every = 5  # control steps per kept sample
    n_fine = len(fine.times)
    kept = list(range(0, n_fine, every)) + ([n_fine - 1] if (n_fine - 1) % every else [])
    np.testing.assert_array_equal(coarse.times, fine.times[kept])
    np.testing.assert_array_equal(coarse.positions, fine.positions[kept])
    np.testing.assert_array_equal(coarse.velocities, fine.velocities[kept])
    fc, cc = fine.metrics["robot_robot_contacts"], coarse.metrics["robot_robot_contacts"]
    assert fc.max() >= 1  # the head-on pair does touch
    ff, cf = fine.metrics["contact_force"], coarse.metrics["contact_force"]
    for j in range(1, len(kept)):
        window = slice(kept[j - 1] + 1, kept[j] + 1)  # the fine samples since the last kept one
        assert cc[j] == fc[window].max()
        assert cf[j] == pytest.approx(ff[window].mean(), rel=1e-9, abs=1e-12)
    assert cc.max() == fc.max()


class _Keeper:
    """Asks for no force and keeps every step's sensed positions and velocities, as a law may."""

    def reset(self, n_robots, robot, dt):
        self.seen = []

    def step(self, sensed, dt):
        self.seen.append((sensed.t, sensed.positions, sensed.velocities,
                          sensed.positions.copy(), sensed.velocities.copy()))
        return np.zeros((sensed.n_robots, 2))


def test_the_states_a_law_sees_stay_as_they_were_and_the_kept_ones_are_the_samples(head_on_text):
    # The kept samples are written straight into the run's arrays; the other steps' states are
    # fresh arrays: nothing a law was given changes after its step, with or without a sample period.
    # The two robots start moving and the paper's disturbance pushes them, so every step differs.
    for period in (None, "0.03"):
        overrides = {"initial.speed_max": "1.0", "plant.disturbance.model": "paper",
                     "simulation.duration": "1.0"}
        if period is not None:
            overrides["simulation.sample_period"] = period
        law = _Keeper()
        result = Simulation(parse_scenario(head_on_text, "headon.yaml", overrides), controller=law).run()
        assert result.status == "completed"
        assert np.ptp(result.positions[:, 0, 0]) > 0 and np.ptp(result.velocities[:, 0, 0]) > 0
        for _, p, v, p_then, v_then in law.seen:
            np.testing.assert_array_equal(p, p_then)
            np.testing.assert_array_equal(v, v_then)
        by_time = {t: (p_then, v_then) for t, _, _, p_then, v_then in law.seen}
        assert len(result.times) < len(law.seen) if period else len(result.times) == len(law.seen)
        for k, t in enumerate(result.times):
            np.testing.assert_array_equal(result.positions[k], by_time[t][0])
            np.testing.assert_array_equal(result.velocities[k], by_time[t][1])


class _BreaksMidway(dict):
    """A sample whose storing a Ctrl-C interrupts after its first few metrics."""

    def items(self):
        for k, item in enumerate(super().items()):
            if k == 3:
                raise KeyboardInterrupt
            yield item


@pytest.mark.parametrize("where", ["region parameters", "metric series"])
def test_a_ctrl_c_inside_a_sample_keeps_whole_samples_only(head_on_text, monkeypatch, where):
    # The interrupt lands after the sample's time is stored and before the rest: the result keeps
    # the samples that are whole, one row of every array per time (the recording needs it).
    import swarm_mj.run.loop as sim_module

    sim = Simulation(parse_scenario(head_on_text, "headon.yaml"))
    calls = {"n": 0}
    if where == "region parameters":
        real = sim_module.regions.parameters

        def parameters(shape):
            calls["n"] += 1
            if calls["n"] == 40:
                raise KeyboardInterrupt
            return real(shape)

        monkeypatch.setattr(sim_module.regions, "parameters", parameters)
    else:
        real_sample = sim.metrics.sample

        def sample(*args, **kwargs):
            calls["n"] += 1
            out = real_sample(*args, **kwargs)
            return _BreaksMidway(out) if calls["n"] == 40 else out

        monkeypatch.setattr(sim.metrics, "sample", sample)
    result = sim.run()
    assert result.status == "interrupted"
    assert len(result.times) == 39
    assert result.positions.shape[0] == result.velocities.shape[0] == result.active.shape[0] == 39
    assert result.ranges.shape[0] == result.inert.shape[0] == result.group_regions.shape[0] == 39
    assert all(len(values) == 39 for values in result.metrics.values())
    assert result.message == f"interrupted at t={result.times[-1]:.3f} s"


@pytest.mark.parametrize(("value", "allowed"), [("0.015", "whole multiple of control_period"),
                                                 ("0.005", "whole multiple of control_period"),
                                                 ("100", "must not exceed duration")])
def test_a_sample_period_that_does_not_fit_is_refused(small_text, value, allowed):
    from swarm_mj.scenario.schema import ScenarioError

    with pytest.raises(ScenarioError) as err:
        parse_scenario(small_text, "small.yaml", {"simulation.sample_period": value})
    text = str(err.value)
    assert "small.yaml" in text and "simulation.sample_period" in text and allowed in text
    assert "\n" not in text


def test_a_sample_period_divides_the_memory_of_the_kept_samples(small_text):
    from swarm_mj.scenario.budget import estimate_memory

    every = estimate_memory(parse_scenario(small_text, "s.yaml"))["recorded samples"]
    tenth = estimate_memory(parse_scenario(small_text, "s.yaml", {"simulation.sample_period": "0.1"}))
    assert tenth["recorded samples"] < every / 9


def test_a_run_reports_its_cpu_time(small):
    result = Simulation(small, duration=0.5).run()
    # process CPU seconds of the loop (the measure on a shared machine): the loop runs on one
    # thread, so no more than its wall time (the model build before it is not counted in either)
    assert 0 < result.cpu_time <= result.wall_time + 0.005
    assert 0 < sum(result.timings.values()) <= result.wall_time  # the parts lie inside the loop
    assert result.summary()["cpu_time"] == round(result.cpu_time, 6)

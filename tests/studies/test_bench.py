from __future__ import annotations

import dataclasses
import json
import math
import time

import numpy as np

from swarm_mj.law.params import ControllerParams
from swarm_mj.run.loop import Simulation
from swarm_mj.studies.bench import (
    PACKED_SPACING,
    PACKED_YIELD_CLEARANCE,
    FloorProbe,
    _measure,
    format_bench,
    packed_start,
    run_bench,
    scaled_scenario,
    write_bench,
)


def test_scaled_scenario_keeps_the_paper_density():
    small, big = scaled_scenario(100, 1.0), scaled_scenario(400, 1.0)
    density = lambda s: s.robots.count / (s.initial.size[0] * s.initial.size[1])  # noqa: E731
    assert math.isclose(density(small), density(big))
    assert big.regions[0].radius == 2 * small.regions[0].radius


def test_bench_reports_ratios_to_the_floor(tmp_path):
    # Structure only: the numbers are machine-dependent and are never asserted against a threshold.
    doc = run_bench([12], seconds=0.05, repeats=1, warmup=0.02)
    row = doc["sizes"][0]
    # the timed window only, not the warm-up: the 24 whole steps between the probe's first call
    # (t = 0.02 s) and its last (the run's last step, t = 0.068 s)
    assert row["robots"] == 12 and row["steps"] == 24
    assert all(
        math.isfinite(row[k]) and row[k] > 0
        for k in ("floor_s", "loop_s", "record_fixed_s", "loop_over_floor", "real_time_factor")
    )
    # what recording adds per step is what a file costs above its fixed part: 0 or more
    assert math.isfinite(row["record_s"]) and row["record_s"] >= 0
    assert row["record_file_s"] > 0
    assert row["loop_over_floor"] > 1  # the loop contains an mj_step of its own
    assert "12" in format_bench(doc)
    path = write_bench(doc, tmp_path / "b.json")
    assert json.loads(path.read_text())["versions"]["mujoco"]


def test_the_runs_end_is_timed_on_its_own_not_charged_to_its_steps(monkeypatch):
    # A run's end (its last sample's fresh coverage, the result's arrays, the checks) comes once a
    # run; in a short window it would weigh as if it came every window. Planted: 0.2 s of CPU in
    # the checks, which run after the last physics step.
    import swarm_mj.run.loop as sim_module

    burn_s = 0.2
    real_check = sim_module.Simulation._check

    def slow_check(self, exp, result):
        start = time.process_time()
        while time.process_time() - start < burn_s:
            pass
        return real_check(self, exp, result)

    monkeypatch.setattr(sim_module.Simulation, "_check", slow_check)
    sc = dataclasses.replace(scaled_scenario(12, 0.07), expect=("inside_fraction >= 0 at end",))
    row, _ = _measure(sc, warmup=0.02)
    assert row["end_of_run_s"] >= burn_s
    assert row["loop_s"] * row["steps"] < burn_s / 2  # the window's 24 steps hold none of it


def test_floor_probe_steps_a_copy_and_leaves_the_run_unchanged():
    # The probe must time the loop's own state (same contacts) without touching it: a probed run's
    # trajectory equals an unprobed one bit for bit, and the probe's scratch state is one step ahead.
    sc = scaled_scenario(30, 0.2)
    plain = Simulation(sc).run()
    sim = Simulation(sc)
    probe = FloorProbe(sim.model, start=0.1)
    sim.step_probe = probe
    probed = sim.run()
    np.testing.assert_array_equal(plain.positions, probed.positions)
    assert probe.steps == 50  # 0.1 s of 2 ms steps, the warm-up not timed
    np.testing.assert_allclose(probe.scratch.qpos, sim.data.qpos, atol=1e-12)


def test_the_packed_bench_starts_the_swarm_in_contact_inside_its_circle_and_times_it_in_contact():
    # The lattice is 1 mm closer than the robots' diameter: every neighbour pair overlaps, and its
    # n points fill the circle of a hexagonal packing at the diameter (the packed scenario's region).
    for n in (30, 100, 1000):
        sc = scaled_scenario(n, 1.0, packed=True)
        points = packed_start(n)
        assert points.shape == (n, 2)
        gaps = np.linalg.norm(points[:, None] - points[None], axis=2) + np.eye(n) * 1e9
        assert np.isclose(gaps.min(), PACKED_SPACING) and PACKED_SPACING < 2.0 * sc.robots.radius
        assert (np.count_nonzero(gaps < 2.0 * sc.robots.radius) / n) > 4.0  # about 6 neighbours each
        # the lattice's outer shell is ragged by less than half a spacing
        assert np.hypot(points[:, 0], points[:, 1]).max() <= sc.regions[0].radius + PACKED_SPACING / 2
        spacing = 2.0 * sc.robots.radius
        assert math.isclose(math.pi * sc.regions[0].radius ** 2, math.sqrt(3.0) / 2.0 * spacing**2 * n)
        assert sc.plant.dynamics.model == "none" and sc.plant.disturbance.model == "paper"
        # its robots outside press the crowd, yielding at every distance (a law given is kept)
        assert sc.controller.apf_yield_clearance == PACKED_YIELD_CLEARANCE == 0.0
        given = scaled_scenario(n, 1.0, packed=True, controller=ControllerParams())
        assert given.controller == ControllerParams()
    n = 30
    packed = run_bench([n], seconds=0.1, repeats=1, warmup=0.5, packed=True)["sizes"][0]
    spread = run_bench([n], seconds=0.1, repeats=1, warmup=0.5)["sizes"][0]
    assert packed["packed"] and not spread["packed"]
    assert packed["contacts_per_step"] >= n / 2
    assert spread["contacts_per_step"] == 0.0
    assert packed["status"] == ["completed"]


def test_bench_packed_with_set_keeps_the_packed_clearance_unless_it_is_set(monkeypatch, tmp_path):
    import swarm_mj.studies.bench as bench
    from swarm_mj.cli.commands import main

    seen = []

    def tiny_bench(*args, controller, overrides, **kwargs):  # the law the CLI asks for, on 6 robots
        seen.append(controller)
        return run_bench([6], seconds=0.02, repeats=1, warmup=0.02, controller=controller,
                         overrides=overrides)

    monkeypatch.setattr(bench, "run_bench", tiny_bench)
    cases = (([], PACKED_YIELD_CLEARANCE), (["--set", "controller.apf_yield_clearance=0.4"], 0.4))
    for extra, clearance in cases:
        assert main(["bench", "--packed", "--robots", "6", "--out", str(tmp_path / "b.json"),
                     "--set", "controller.rbf_width=9", *extra]) == 0
        assert seen[-1].rbf_width == 9.0 and seen[-1].apf_yield_clearance == clearance
        # the JSON's overrides are what was asked for, the law that ran in its controller
        settings = json.loads((tmp_path / "b.json").read_text())["settings"]
        assert ("controller.apf_yield_clearance" in settings["overrides"]) is bool(extra)
        assert settings["controller"]["apf_yield_clearance"] == clearance


def test_a_bench_run_that_stops_before_its_window_is_one_line_and_exit_1(monkeypatch, capsys, tmp_path):
    import swarm_mj.studies.bench as bench
    from swarm_mj.cli.commands import main

    def stopped(*args, **kwargs):
        raise RuntimeError("bench run with 12 robots: nothing timed (diverged at t=0.5 s: ...)")

    monkeypatch.setattr(bench, "run_bench", stopped)
    assert main(["bench", "--robots", "12", "--out", str(tmp_path / "b.json")]) == 1
    err = capsys.readouterr().err
    assert err.strip() == "swarm-mj bench: bench run with 12 robots: nothing timed (diverged at t=0.5 s: ...)"
    assert not (tmp_path / "b.json").exists()


def test_bench_set_replaces_the_law_parameters_and_refuses_other_sections(monkeypatch, capsys, tmp_path):
    import swarm_mj.studies.bench as bench
    from swarm_mj.cli.commands import main

    seen = {}

    def fake(sizes, seconds, repeats, warmup, progress, packed, controller, overrides):
        seen["controller"], seen["overrides"] = controller, overrides
        return run_bench([6], seconds=0.02, repeats=1, warmup=0.02, controller=controller,
                         overrides=overrides)

    monkeypatch.setattr(bench, "run_bench", fake)
    out = tmp_path / "b.json"
    assert main(["bench", "--robots", "6", "--out", str(out), "--set", "controller.rbf_width=9",
                 "--set", "controller.rbf_tracking_levels=[-6, 0, 6]"]) == 0
    assert seen["controller"].rbf_width == 9.0 and seen["controller"].rbf_tracking_levels == (-6.0, 0.0, 6.0)
    settings = json.loads(out.read_text())["settings"]
    assert settings["overrides"] == {"controller.rbf_width": "9",
                                     "controller.rbf_tracking_levels": "[-6, 0, 6]"}
    assert settings["controller"]["rbf_width"] == 9.0
    # the law that ran is the one asked for: 3 x 3 x 3 x 3 centres
    sim = Simulation(scaled_scenario(6, 0.02, controller=seen["controller"]))
    assert sim.controller.state.weights.shape == (6, 81, 2)
    capsys.readouterr()
    for bad, what in (("robots.count=9", "only controller.KEY=VALUE applies"),
                      ("controller.rbf_widt=9", "unknown key"),
                      ("controller.rbf_width=-1", "must be a positive finite number")):
        assert main(["bench", "--robots", "6", "--out", str(tmp_path / "c.json"), "--set", bad]) == 2
        err = capsys.readouterr().err.strip()
        assert what in err and len(err.splitlines()) == 1
    assert not (tmp_path / "c.json").exists()

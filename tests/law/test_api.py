from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from swarm_mj import load_scenario, run_scenario
from swarm_mj.cli.commands import main
from swarm_mj.geometry import regions
from swarm_mj.law import paper as ctl
from swarm_mj.law.api import LAW_METRICS, ControllerError, RobotInfo, Sensed
from swarm_mj.law.paper_controller import PaperController
from swarm_mj.law.registry import load_controller, make_controller
from swarm_mj.run.loop import Simulation

ROOT = Path(__file__).resolve().parents[2]
SMOKE = ROOT / "scenarios" / "smoke.yaml"


def _same_run(a, b) -> None:
    assert a.status == b.status == "completed"
    assert np.array_equal(a.positions, b.positions) and np.array_equal(a.velocities, b.velocities)
    for name in a.metrics:
        assert np.array_equal(a.metrics[name], b.metrics[name], equal_nan=True), name
    assert [c.observed for c in a.checks] == [c.observed for c in b.checks]


def test_the_paper_law_through_the_interface_is_the_same_run_bit_for_bit_with_a_plugged_step():
    # The step function is pluggable (the compiled kernel drops in here): a wrapper that calls the
    # numpy step gives the same trajectory and metrics, bit for bit, and is called once per control step.
    sc = load_scenario(SMOKE)
    calls = []

    def counted(params, state, obs, dt, *, in_place):
        calls.append(dt)
        return ctl.step(params, state, obs, dt, in_place=in_place)

    # the loop's step="numpy" picks the same reference step for a PaperController without its own
    default = run_scenario(sc, dynamics="contact", duration=3.0, step="numpy")
    plugged = run_scenario(sc, dynamics="contact", duration=3.0, controller=PaperController(step_fn=counted))
    named = run_scenario(sc, dynamics="contact", duration=3.0, controller="paper", step="numpy")
    _same_run(default, plugged)
    _same_run(default, named)
    assert len(calls) == len(default.times) and set(calls) == {sc.simulation.control_period}


def _sensed(p, active=None, inert=None, sensing_range=2.0) -> Sensed:
    n = len(p)
    return Sensed(0.0, p, np.zeros_like(p), np.ones(n, bool) if active is None else active,
                  np.zeros(n, dtype=np.int64), (regions.circle(5.0),), np.zeros((1, 2)), np.zeros((1, 2)),
                  sensing_range, inert)


def test_neighbors_are_exactly_the_live_pairs_within_the_radius_and_never_beyond_the_sensing_range():
    rng = np.random.default_rng(3)
    p = rng.uniform(-4, 4, (60, 2))
    active = rng.random(60) > 0.2
    sensed = _sensed(p, active, sensing_range=2.0)
    for radius, limit in ((1.0, 1.0), (2.0, 2.0), (5.0, 2.0)):  # a wider ask is cut to the range
        i, j = sensed.neighbors(radius)
        got = set(zip(i.tolist(), j.tolist(), strict=True))
        dist = np.linalg.norm(p[:, None] - p[None, :], axis=2)
        want = {(a, b) for a in range(60) for b in range(60)
                if a != b and active[a] and active[b] and dist[a, b] <= limit}
        assert got == want and len(i) == len(want)


def test_obstacle_pairs_are_the_inert_bodies_within_the_radius():
    p = np.array([[0.0, 0.0], [1.0, 0.0], [3.0, 0.0], [0.0, 0.5]])
    inert = np.array([False, True, True, False])
    active = ~inert
    robots, bodies = _sensed(p, active, inert, sensing_range=2.5).obstacle_pairs(1.5)
    assert sorted(zip(robots.tolist(), map(tuple, bodies.tolist()), strict=True)) == [
        (0, (1.0, 0.0)), (3, (1.0, 0.0))]


class _Still:
    """Asks for no force: robots drift with the plant's forces alone."""

    def reset(self, n_robots, robot, dt):
        self.n, self.robot, self.dt = n_robots, robot, dt

    def step(self, sensed, dt):
        return np.zeros((sensed.n_robots, 2))


def test_a_controller_gets_n_robots_its_body_and_the_control_period():
    sc = load_scenario(SMOKE)
    law = _Still()
    Simulation(sc, controller=law, duration=0.1)
    assert law.n == sc.robots.count and law.dt == sc.simulation.control_period
    # and the plant's declared growth (swarm_mj.law.envelope), never the plant itself
    bound = ((0, 0.02, 2, 0), (0, 0.1, 0, 3), (1, 0.01, 1, 0), (1, 0.03, 2, 2),
             (0, 0.3, 0, 0), (1, 0.3, 0, 0))
    assert law.robot == RobotInfo(sc.robots.mass, sc.robots.radius, sc.robots.force_limit, bound)


def test_checks_on_the_paper_laws_internals_are_na_for_a_controller_without_them(capsys):
    checks = [f"{m} <= 1e9 at end" for m in LAW_METRICS] + ["live_robots >= 12 at end"]
    sc = load_scenario(SMOKE, {"expect": "[" + ", ".join(checks) + "]"})
    result = run_scenario(sc, duration=0.5, controller=_Still)
    assert [c.verdict for c in result.checks] == ["n/a"] * len(LAW_METRICS) + ["PASS"]
    assert result.passed  # n/a counts neither for nor against
    for name in LAW_METRICS:
        assert np.all(np.isnan(result.metrics[name]))
    paper = run_scenario(sc, duration=0.5)
    assert [c.verdict for c in paper.checks[:3]] == ["PASS"] * 3  # the paper law provides them
    assert main(["run", str(SMOKE), "--duration", "0.5", "--quiet", "--controller",
                 "tests.law.test_api:_Still", "--set", "expect=[consensus_error <= 1 at end]"]) == 0
    assert "n/a (the controller _Still does not provide it)" in capsys.readouterr().out


def test_forces_of_the_wrong_shape_are_a_clear_error():
    class Bad(_Still):
        def step(self, sensed, dt):
            return np.zeros(3)

    with pytest.raises(ControllerError, match=r"Bad.step returned an array of shape \(3,\).*\(12, 2\)"):
        run_scenario(load_scenario(SMOKE), duration=0.1, controller=Bad)


@pytest.mark.parametrize(("spec", "message"), [
    ("no_such_module_xyz:Law", "module 'no_such_module_xyz' not found"),
    ("swarm_mj.geometry.regions:NoSuchLaw", "'swarm_mj.geometry.regions' has no 'NoSuchLaw'"),
    ("collections:OrderedDict", "OrderedDict is not a controller"),
    ("swarm_mj.geometry.regions:Shape", "calling it without arguments failed"),
    ("bogus", "use a built-in name (paper, cheah2009) or package.module:Class"),
])
def test_a_bad_controller_spec_is_one_line_and_exit_2(spec, message, capsys):
    assert main(["run", str(SMOKE), "--controller", spec]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and "Traceback" not in err
    with pytest.raises(ControllerError, match="--controller"):
        load_controller(spec)


def test_factories_and_instances_are_both_accepted():
    assert isinstance(make_controller(PaperController), PaperController)
    law = _Still()
    assert make_controller(law) is law
    assert type(load_controller("cheah2009")).__name__ == "Cheah2009Controller"


# The README's example controller, run exactly as the README shows it.
EXAMPLES = ROOT / "examples"


def test_the_readme_example_is_the_shipped_file_and_at_most_30_lines():
    text = (EXAMPLES / "simple_controller.py").read_text()
    assert len(text.splitlines()) <= 30
    readme = (ROOT / "README.md").read_text()
    assert text.strip() in readme  # the README shows the file itself, not a copy that can drift


def test_the_readme_example_runs_from_the_command_line():
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(EXAMPLES)])}
    done = subprocess.run([sys.executable, "-m", "swarm_mj", "run", "smoke", "--quiet", "--controller",
                           "simple_controller:SimpleController"], cwd=ROOT, env=env, text=True,
                          capture_output=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "controller=SimpleController" in done.stdout and "PASSED" in done.stdout


def test_the_readme_example_runs_from_python_and_forms_the_swarm(monkeypatch):
    monkeypatch.syspath_prepend(str(EXAMPLES))
    from simple_controller import SimpleController

    result = run_scenario(load_scenario("smoke"), controller=SimpleController)
    assert result.passed  # smoke's own checks: inside the region at 6, 12, 16 s; no contact
    assert result.metrics["inside_fraction"][0] < 0.95  # it had to gather the robots


def test_rerun_from_repeats_a_run_under_its_controller(tmp_path, capsys):
    summary = tmp_path / "s.json"
    assert main(["run", str(SMOKE), "--duration", "1", "--quiet", "--controller", "cheah2009",
                 "--summary", str(summary)]) in (0, 1)
    assert '"controller": "cheah2009"' in summary.read_text()
    capsys.readouterr()
    assert main(["rerun-from", str(summary)]) == 0
    assert "identical" in capsys.readouterr().out
    # the same summary replayed under the paper law would differ: the controller was really used
    paper = run_scenario(load_scenario(SMOKE), duration=1.0)
    cheah = run_scenario(load_scenario(SMOKE), duration=1.0, controller="cheah2009")
    assert not np.array_equal(paper.positions, cheah.positions)

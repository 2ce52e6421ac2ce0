"""narrow_space's geometry at other speeds and headings (scenarios/speeds/): the cases where the law
without its actuator envelope ran away, run with and without it."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from swarm_mj.run.loop import run_scenario
from swarm_mj.scenario.load import load_scenario

ROOT = Path(__file__).resolve().parents[2]
SPEEDS = ROOT / "scenarios" / "speeds"


def _tool():
    spec = importlib.util.spec_from_file_location("speed_cases", ROOT / "tools" / "speed_cases.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_speed_cases_are_what_their_tool_writes():
    tool = _tool()
    shipped = sorted(p.name for p in SPEEDS.glob("*.yaml"))
    assert shipped == sorted(f"{axis}{v:g}.yaml" for axis, v in tool.CASES)
    for axis, v in tool.CASES:
        path = SPEEDS / f"{axis}{v:g}.yaml"
        assert path.read_text() == tool.case(axis, v), f"{path.name}: rerun tools/speed_cases.py"
        sc = load_scenario(path)
        assert sc.reference.velocity == ((v, 0.0) if axis == "x" else (0.0, v))


@pytest.mark.parametrize("case,seed", [("x7", 100), ("y5", 100)])
def test_without_the_envelope_the_fast_cases_run_away_and_with_it_they_pass(case, seed):
    path = SPEEDS / f"{case}.yaml"
    off = run_scenario(load_scenario(path, {"controller.envelope": "false"}), seed=seed, duration=2.0)
    assert off.status == "diverged"
    # the message names the robot, its speed and how far the plant's push is past the actuators
    assert "actuator margin -" in off.message
    on = run_scenario(load_scenario(path), seed=seed)
    assert on.status == "completed"
    assert all(c.passed for c in on.checks), [c.expectation.text for c in on.checks if not c.passed]


def test_a_speed_case_is_found_by_its_shipped_name(tmp_path, monkeypatch):
    from swarm_mj.scenario.registry import scenario_path

    monkeypatch.chdir(tmp_path)  # not from the repository: the shipped folder resolves it
    assert scenario_path("speeds/y5").read_text() == (SPEEDS / "y5.yaml").read_text()
    assert str(scenario_path("elsewhere/y5")) == "elsewhere/y5"  # a path of the user's, as given

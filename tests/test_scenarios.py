"""Every shipped scenario loads and builds; the smoke scenario and the paper's run pass their checks."""

from __future__ import annotations

from pathlib import Path

import pytest

from swarm_mj import load_scenario, run_scenario
from swarm_mj.cli import main
from swarm_mj.model import build_spec

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = sorted((ROOT / "scenarios").glob("*.yaml"))


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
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


def test_smoke_fails_when_its_expectation_cannot_hold(tmp_path):
    text = (ROOT / "scenarios" / "smoke.yaml").read_text().replace(
        "inside_fraction >= 0.95 at t=16", "inside_fraction >= 0.95 at t=0.5")
    bad = tmp_path / "smoke_early.yaml"
    bad.write_text(text)
    assert main(["run", str(bad), "--quiet"]) == 1


@pytest.mark.slow
@pytest.mark.parametrize("dynamics", ["contact", "ideal"])
def test_narrow_space_reproduces_paper_figure_1(dynamics):
    result = run_scenario(load_scenario(ROOT / "scenarios" / "narrow_space.yaml"), dynamics=dynamics)
    failed = [c.expectation.text for c in result.checks if c.verdict == "FAIL"]
    assert result.status == "completed", result.message
    assert not failed

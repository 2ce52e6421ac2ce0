from __future__ import annotations

import json
import math

from swarm_mj.bench import format_bench, run_bench, scaled_scenario, write_bench


def test_scaled_scenario_keeps_the_paper_density():
    small, big = scaled_scenario(100, 1.0), scaled_scenario(400, 1.0)
    density = lambda s: s.robots.count / (s.initial.size[0] * s.initial.size[1])  # noqa: E731
    assert math.isclose(density(small), density(big))
    assert big.regions[0].radius == 2 * small.regions[0].radius


def test_bench_reports_ratios_to_the_floor(tmp_path):
    # Structure only: the numbers are machine-dependent and are never asserted against a threshold.
    doc = run_bench([12], seconds=0.05, repeats=1, warmup=0.02)
    row = doc["sizes"][0]
    assert row["robots"] == 12 and row["steps"] == 25
    assert all(
        math.isfinite(row[k]) and row[k] > 0 for k in ("floor_s", "loop_s", "record_s", "loop_over_floor")
    )
    assert "12" in format_bench(doc)
    path = write_bench(doc, tmp_path / "b.json")
    assert json.loads(path.read_text())["versions"]["mujoco"]

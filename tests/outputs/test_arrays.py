"""Saving a run's arrays and reading them back."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from fixture_texts import ring_run

from swarm_mj import parse_scenario
from swarm_mj.outputs.arrays import load_run, save_run
from swarm_mj.run.loop import RunResult, Simulation

TEXT = ring_run("arrays_test", seed=5, radius=0.25, wall_y=1.0, duration=0.5, hole=False)


@pytest.fixture(scope="module")
def result() -> RunResult:
    return Simulation(parse_scenario(TEXT, "t.yaml"), dynamics="ideal").run()


def test_round_trip(result: RunResult, tmp_path: Path) -> None:
    path = save_run(result, tmp_path / "run.npz")
    assert path == tmp_path / "run.npz"
    run = load_run(path)
    for name in ("times", "positions", "velocities", "ref_positions", "region", "active"):
        np.testing.assert_array_equal(getattr(run, name), getattr(result, name), err_msg=name)
    assert run.metrics.keys() == result.metrics.keys()
    for name, series in result.metrics.items():
        np.testing.assert_array_equal(run.metrics[name], series)
    assert run.status == "completed" and run.message == ""
    assert run.scenario.name == "arrays_test" and run.scenario.seed == 5
    assert run.scenario.robots.radius == 0.25 and run.scenario.robots.count == 6
    assert [(w.center, w.size) for w in run.scenario.walls] == [((20.0, 1.0), (1.0, 4.0))]
    assert run.scenario.source == result.scenario.source
    assert run.summary() == json.loads(json.dumps(result.summary()))


def test_plain_numpy_can_read_it_and_the_name_is_kept(result: RunResult, tmp_path: Path) -> None:
    path = save_run(result, tmp_path / "run.data")  # numpy would append .npz to a bare name
    assert [p.name for p in tmp_path.iterdir()] == ["run.data"]
    with np.load(path, allow_pickle=False) as z:
        assert z["positions"].shape == result.positions.shape
        assert "metric_inside_fraction" in z.files


def test_other_npz_files_are_refused(tmp_path: Path) -> None:
    path = tmp_path / "other.npz"
    np.savez(path, x=np.zeros(3))
    with pytest.raises(ValueError, match="not a swarm_mj run file"):
        load_run(path)

from __future__ import annotations

import csv

import pytest

from swarm_mj import ScenarioError
from swarm_mj.sweep import jobs, parse_grid, run_job, split_values, summarize, sweep

TEXT = """
robots: {count: 4, radius: 0.2}
initial: {size: [8.0, 8.0], speed_max: 0.5, min_separation: 1.5}
reference: {velocity: [1.0, 0.0]}
regions: [{start: 0.0, shape: circle, radius: 3.0}]
simulation: {duration: 0.5}
expect: ["min_distance > 0.4 always"]
"""


def _rows(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def test_values_split_on_top_level_commas_only():
    assert split_values("1.0,1.3, [0.004,1.0]") == ["1.0", "1.3", "[0.004,1.0]"]
    with pytest.raises(ScenarioError, match="KEY=V1,V2"):
        parse_grid(["controller.k_v"])


def test_bad_values_fail_before_any_run():
    with pytest.raises(ScenarioError, match=r"controller\.k_v: -1\.0 must be"):
        jobs(TEXT, "t.yaml", {"controller.k_v": ["1.0", "-1.0"]}, [0], ["ideal"])


def test_failed_run_is_a_row_not_an_exception():
    job = jobs(TEXT, "t.yaml", {"robots.force_limit": ["0.001"], "plant.dynamics.params.c_xx": ["50.0"]},
               [0], ["ideal"])[0]
    row = run_job(job)
    # f_x = 50 v_x^2 against a 1 mN actuator: the speed runs away and the divergence guard stops the run
    assert row["passed"] is False and row["status"] == "diverged"
    assert row["error"].startswith("diverged at t=") and "f_i outgrew the control authority" in row["error"]


def test_sweep_is_the_product_resumable_and_equal_across_workers(tmp_path):
    grid = {"controller.k_v": ["8.0", "10.0"], "robots.radius": ["0.2", "0.3"]}
    one, two = tmp_path / "one.csv", tmp_path / "two.csv"
    assert sweep(TEXT, "t.yaml", grid, [0, 1], ["contact", "ideal"], one, workers=1) == (16, 0, 0)
    assert sweep(TEXT, "t.yaml", grid, [0, 1], ["contact", "ideal"], two, workers=2)[0] == 16
    key = lambda r: (r["controller.k_v"], r["robots.radius"], r["seed"], r["dynamics"])  # noqa: E731
    strip = lambda r: {k: v for k, v in r.items() if k != "wall_time"}  # noqa: E731
    rows_one = sorted(_rows(one), key=key)
    assert [strip(r) for r in rows_one] == [strip(r) for r in sorted(_rows(two), key=key)]
    assert len({key(r) for r in rows_one}) == 16
    # rerunning skips everything; a grown grid runs only what is new
    assert sweep(TEXT, "t.yaml", grid, [0, 1], ["contact", "ideal"], one, workers=1) == (0, 0, 16)
    assert sweep(TEXT, "t.yaml", grid, [0, 1, 2], ["contact", "ideal"], one, workers=1)[:1] == (8,)
    assert "pass rate 100%" in summarize(one, "min_distance")


@pytest.mark.slow  # starts a local Ray instance (about 10 s)
def test_sweep_through_ray_equals_the_local_run(tmp_path):
    ray = pytest.importorskip("ray")
    grid = {"controller.k_v": ["8.0", "10.0"]}
    local, remote = tmp_path / "local.csv", tmp_path / "ray.csv"
    sweep(TEXT, "t.yaml", grid, [0, 1], ["ideal"], local, workers=1)
    try:
        sweep(TEXT, "t.yaml", grid, [0, 1], ["ideal"], remote, ray_address="local")
    finally:
        ray.shutdown()
    key = lambda r: (r["controller.k_v"], r["seed"])  # noqa: E731
    strip = lambda r: {k: v for k, v in r.items() if k != "wall_time"}  # noqa: E731
    assert [strip(r) for r in sorted(_rows(local), key=key)] == [
        strip(r) for r in sorted(_rows(remote), key=key)
    ]


def test_an_interrupted_row_is_run_again_on_resume(tmp_path):
    out = tmp_path / "s.csv"
    assert sweep(TEXT, "t.yaml", {}, [0, 1], ["ideal"], out, workers=1) == (2, 0, 0)
    rows = _rows(out)
    rows[0]["status"] = "interrupted"  # what a worker signalled mid-run writes
    with open(out, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    assert sweep(TEXT, "t.yaml", {}, [0, 1], ["ideal"], out, workers=1) == (1, 0, 1)
    after = _rows(out)
    assert sorted(r["seed"] for r in after) == ["0", "1"]  # the interrupted row was replaced
    assert all(r["status"] == "completed" for r in after)

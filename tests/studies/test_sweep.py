from __future__ import annotations

import csv

import pytest

from swarm_mj import ScenarioError
from swarm_mj.studies.sweep import jobs, load_sweep, parse_grid, run_job, split_values, summarize, sweep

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
    # a reference at rest and no disturbance: the plant's declared bound allows the scenario (a
    # reference no law can hold is refused before any run), but the robots start moving
    grid = {"robots.force_limit": ["0.001"], "plant.dynamics.params.c_xx": ["50.0"],
            "reference.velocity": ["[0.0, 0.0]"], "plant.disturbance.model": ["none"]}
    row = run_job(jobs(TEXT, "t.yaml", grid, [0], ["ideal"])[0])
    # f_x = 50 v_x^2 against a 1 mN actuator: the speed runs away and the divergence guard stops the run
    assert row["passed"] is False and row["status"] == "diverged"
    assert row["error"].startswith("diverged at t=") and "f_i outgrew the control authority" in row["error"]


def test_a_reference_no_law_can_hold_fails_before_any_run():
    grid = {"robots.force_limit": ["0.001"], "plant.dynamics.params.c_xx": ["50.0"]}
    with pytest.raises(ScenarioError, match=r"reference.velocity: at 1, 0 m/s .* no law can hold"):
        jobs(TEXT, "t.yaml", grid, [0], ["ideal"])


def test_sweep_is_the_product_resumable_and_equal_across_workers(tmp_path):
    grid = {"controller.k_v": ["8.0", "10.0"], "robots.radius": ["0.2", "0.3"]}
    one, two = tmp_path / "one.csv", tmp_path / "two.csv"
    assert sweep(TEXT, "t.yaml", grid, [0, 1], ["contact", "ideal"], one, workers=1) == (16, 0, 0)
    assert sweep(TEXT, "t.yaml", grid, [0, 1], ["contact", "ideal"], two, workers=2)[0] == 16
    key = lambda r: (r["controller_k_v"], r["robots_radius"], r["seed"], r["dynamics"])  # noqa: E731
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
    key = lambda r: (r["controller_k_v"], r["seed"])  # noqa: E731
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


def test_column_names_are_snake_case():
    from swarm_mj.studies.sweep import column_name

    assert column_name("inside_fraction >= 0.95 at t=6") == "inside_fraction_ge_0_95_at_t_6"
    assert column_name("min_distance > 0.4 after t=2") == "min_distance_gt_0_4_after_t_2"
    assert column_name("robot_wall_contacts == 0 always") == "robot_wall_contacts_eq_0_always"
    assert column_name("x <= -1.5 at the end") == "x_le_neg_1_5_at_the_end"
    assert column_name("controller.k_v") == "controller_k_v"


def test_the_table_is_tidy_sorted_and_one_call_from_python(tmp_path):
    import re

    from swarm_mj.studies.sweep import load_sweep

    out = tmp_path / "s.csv"
    grid = {"controller.k_v": ["10.0", "8.0"]}
    sweep(TEXT, "t.yaml", grid, [1, 0], ["ideal", "contact"], out, workers=2)
    header = out.read_text().splitlines()[0].split(",")
    assert all(re.fullmatch(r"[a-z][a-z0-9_]*", name) for name in header), header
    assert header[:4] == ["scenario", "controller_k_v", "seed", "dynamics"]
    assert "check_min_distance_gt_0_4_always" in header and "worst_min_distance_gt_0_4_always" in header
    records = load_sweep(out)
    assert [(r["controller_k_v"], r["seed"], r["dynamics"]) for r in records] == [
        (k, s, d) for k in (8.0, 10.0) for s in (0, 1) for d in ("contact", "ideal")]
    first = records[0]
    assert first["scenario"] == "t" and first["passed"] is True and first["status"] == "completed"
    assert first["check_min_distance_gt_0_4_always"] is True
    assert first["worst_min_distance_gt_0_4_always"] == first["min_distance"]  # worst over the run
    assert isinstance(first["wall_time"], float) and first["merge_time"] is None


def test_load_sweep_frame_is_a_dataframe(tmp_path):
    pd = pytest.importorskip("pandas")
    from swarm_mj.studies.sweep import load_sweep, load_sweep_frame

    out = tmp_path / "s.csv"
    sweep(TEXT, "t.yaml", {}, [0, 1], ["ideal"], out, workers=1)
    frame = load_sweep_frame(out)
    assert isinstance(frame, pd.DataFrame) and list(frame["seed"]) == [0, 1]
    assert frame.to_dict("records")[0]["scenario"] == load_sweep(out)[0]["scenario"]


@pytest.fixture
def three_rows(tmp_path):
    out = tmp_path / "s.csv"
    assert sweep(TEXT, "t.yaml", {}, [0, 1, 2], ["ideal"], out, workers=1) == (3, 0, 0)
    return out


@pytest.mark.parametrize("cut", ["half the last line", "inside the last field"])
def test_a_cut_last_line_is_dropped_and_run_again_never_glued(three_rows, cut):
    from swarm_mj.files.atomic import temporaries
    from swarm_mj.studies.sweep import load_sweep, read_table

    data = three_rows.read_bytes()
    whole = data.rstrip(b"\n").rsplit(b"\n", 1)[0] + b"\n"  # the file without its last row
    last = data[len(whole):]
    keep = len(last) // 2 if cut == "half the last line" else len(last) - 2  # "-2": newline and a digit
    three_rows.write_bytes(whole + last[:keep])
    table = read_table(three_rows)
    assert table.cut is not None and len(table.rows) == 2 and table.bad == []
    messages = []
    assert sweep(TEXT, "t.yaml", {}, [0, 1, 2], ["ideal"], three_rows, workers=1,
                 progress=messages.append)[:3] == (1, 0, 2)
    assert any("was cut short" in m for m in messages)
    lines = three_rows.read_text().splitlines()
    assert len(lines) == 4 and read_table(three_rows).bad == []  # header and three whole rows, none glued
    strip = lambda r: {k: v for k, v in r.items() if k != "wall_time"}  # noqa: E731
    again = load_sweep(three_rows)
    assert [r["seed"] for r in again] == [0, 1, 2]
    three_rows.write_bytes(data)
    assert [strip(r) for r in again] == [strip(r) for r in load_sweep(three_rows)]  # the same rows
    three_rows.write_bytes(whole + last[:keep])  # and nothing of the cut line was kept
    assert temporaries(three_rows.parent) == []


def test_garbage_lines_are_refused_never_counted(three_rows, capsys):
    from swarm_mj.cli.commands import main
    from swarm_mj.studies.sweep import load_sweep

    before = three_rows.read_bytes()
    three_rows.write_bytes(before + b"garbage that is no row\n1,2,3\n")
    refused = r"line 5 is not a row of this sweep \(1 fields.*nor is 1 other line;"
    with pytest.raises(ScenarioError, match=refused):
        sweep(TEXT, "t.yaml", {}, [0, 1, 2, 3], ["ideal"], three_rows, workers=1)
    with pytest.raises(ScenarioError, match="line 5 is not a row"):
        summarize(three_rows)
    with pytest.raises(ScenarioError, match="line 5 is not a row"):
        load_sweep(three_rows)
    assert main(["sweep", "--summarize", str(three_rows)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "line 5 is not a row of this sweep" in err
    assert three_rows.read_bytes() == before + b"garbage that is no row\n1,2,3\n"  # nothing lost
    three_rows.write_bytes(before)
    assert summarize(three_rows).startswith("3 runs;")


@pytest.mark.parametrize("bad", ["passed=maybe", "seed=x", "dynamics=fast", "status=??", "metric=abc",
                                 "check=1"])
def test_a_row_with_a_value_of_the_wrong_kind_is_not_a_row(three_rows, bad):
    rows = _rows(three_rows)
    column = {"passed": "passed", "seed": "seed", "dynamics": "dynamics", "status": "status",
              "metric": "min_distance", "check": "check_min_distance_gt_0_4_always"}[bad.split("=")[0]]
    rows[1][column] = bad.split("=")[1]
    with open(three_rows, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]), lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    with pytest.raises(ScenarioError, match=f"line 3 is not a row of this sweep \\({column}"):
        summarize(three_rows)


def test_foreign_and_old_csvs_are_refused(tmp_path):
    foreign = tmp_path / "f.csv"
    foreign.write_text("a,b\n1,2\n")
    with pytest.raises(ScenarioError, match="not a sweep CSV"):
        summarize(foreign)
    old = tmp_path / "old.csv"
    old.write_text("seed,dynamics,status,passed,error,wall_time,check: x > 1 always\n"
                   "0,ideal,completed,True,,1,True\n")
    with pytest.raises(ScenarioError, match="before the columns were renamed"):
        sweep(TEXT, "t.yaml", {}, [0], ["ideal"], old, workers=1)
    binary = tmp_path / "b.csv"
    binary.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(ScenarioError, match="not UTF-8"):
        summarize(binary)


def test_a_cut_header_starts_the_file_again(tmp_path):
    out = tmp_path / "s.csv"
    out.write_text("scenario,seed,dyn")  # killed while writing the header
    messages = []
    assert sweep(TEXT, "t.yaml", {}, [0], ["ideal"], out, workers=1, warn=messages.append) == (1, 0, 0)
    assert any("header was cut short" in m for m in messages)
    assert out.read_text().startswith("scenario,seed,dynamics,step,status,")
    assert len(out.read_text().splitlines()) == 2


def test_a_check_that_cannot_apply_is_n_a_in_the_csv_and_the_sweep_reads_and_resumes_it(tmp_path):
    # contacts do not exist in the ideal dynamics: the check is n/a there, and the file that holds
    # it is the sweep's own (read back, summarised and resumed), not a foreign one
    from swarm_mj.studies.sweep import load_sweep

    text = TEXT.replace('expect: ["min_distance > 0.4 always"]',
                        'expect: ["min_distance > 0.4 always", "robot_robot_contacts == 0 always"]')
    out = tmp_path / "s.csv"
    assert sweep(text, "t.yaml", {}, [0], ["contact", "ideal"], out, workers=1) == (2, 0, 0)
    rows = {r["dynamics"]: r for r in load_sweep(out)}
    column = "check_robot_robot_contacts_eq_0_always"
    assert rows["contact"][column] is True and rows["ideal"][column] == "n/a"
    assert rows["ideal"]["passed"] is True  # n/a counts neither for nor against
    assert sweep(text, "t.yaml", {}, [0], ["contact", "ideal"], out, workers=1) == (0, 0, 2)
    assert "pass rate 100%" in summarize(out, "min_distance")


def test_a_row_names_its_step_and_a_resume_with_another_step_runs_its_own_rows(tmp_path):
    # The step is a key column: resuming with another step does not mistake the rows of one for
    # the other's (the same law, but a user comparing the two must get both).
    out = tmp_path / "s.csv"
    assert sweep(TEXT, "t.yaml", {}, [0], ["ideal"], out, workers=1, step="compiled") == (1, 0, 0)
    assert sweep(TEXT, "t.yaml", {}, [0], ["ideal"], out, workers=1, step="compiled") == (0, 0, 1)
    assert sweep(TEXT, "t.yaml", {}, [0], ["ideal"], out, workers=1, step="numpy") == (1, 0, 0)
    rows = load_sweep(out)
    assert sorted(r["step"] for r in rows) == ["compiled", "numpy"]
    assert len({r["inside_fraction"] for r in rows}) == 1  # the same law: the same final metric

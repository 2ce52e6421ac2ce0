"""The rerun recording, read back with rerun's own reader."""

from __future__ import annotations

import dataclasses
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pytest
import yaml
from fixture_texts import ring_run
from rerun.chunk import RrdReader

from swarm_mj import parse_scenario
from swarm_mj.files.atomic import temporaries
from swarm_mj.outputs.figure import region_boundaries
from swarm_mj.outputs.record import (
    APPLICATION_ID,
    BOUNDARY_POINTS,
    EVENTS,
    METADATA,
    REFERENCE,
    REGION,
    ROBOTS,
    SCENARIO_TEXT,
    SINGLE_INSTANTS,
    TIME_PANEL_HAS_PLAY_STATE,
    TIMELINE,
    VELOCITIES,
    WALLS,
    recording_id,
    write_rrd,
)
from swarm_mj.run.loop import RunResult, Simulation
from swarm_mj.scenario.expectations import METRICS

# Six robots for 1.5 s; the circle turns into a ring from t = 0.5 s so the region has a hole at the
# end; one wall far ahead of the start area.
TEXT = ring_run("rec_test", seed=3)
N = 6
SAMPLES = 151  # t = 0, 0.01, ..., 1.5 s


@pytest.fixture(scope="module")
def result() -> RunResult:
    return Simulation(parse_scenario(TEXT, "t.yaml"), dynamics="ideal").run()


@pytest.fixture(scope="module")
def rrd(result: RunResult, tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_rrd(result, tmp_path_factory.mktemp("rrd") / "run.rrd")


def _tables(path: Path, entity: str, *, static: bool = False) -> list[pa.Table]:
    """The chunks of one entity as tables (temporal ones sorted by time)."""
    chunks = [c for c in RrdReader(path).stream() if c.entity_path == "/" + entity and c.is_static == static]
    tables = [pa.Table.from_batches([c.to_record_batch()]) for c in chunks]
    if not static:
        tables.sort(key=lambda t: t.column(TIMELINE)[0].value)
    return tables


def _column(path: Path, entity: str, component: str, *, static: bool = False) -> tuple[np.ndarray, list[Any]]:
    """(times in s, values) of one component of an entity, across its chunks."""
    times: list[np.ndarray] = []
    values: list[Any] = []
    for table in _tables(path, entity, static=static):
        if component not in table.column_names:
            continue
        if not static:
            times.append(table.column(TIMELINE).cast(pa.int64()).to_numpy() * 1e-9)
        values.extend(table.column(component).to_pylist())
    return (np.concatenate(times) if times else np.zeros(0)), values


def test_run_is_the_expected_size(result: RunResult) -> None:
    assert result.status == "completed"
    assert result.positions.shape == (SAMPLES, N, 2)


def test_stores_ids_and_entity_paths(rrd: Path, result: RunResult) -> None:
    reader = RrdReader(rrd)
    (recording,) = reader.recordings()
    assert recording.application_id == APPLICATION_ID
    assert recording.recording_id == recording_id("rec_test", 3, "ideal")
    assert len(reader.blueprints()) == 1  # the layout travels in the file
    paths = {c.entity_path for c in reader.stream()}
    expected = {ROBOTS, VELOCITIES, REFERENCE, REGION, WALLS, SCENARIO_TEXT, METADATA}
    expected |= {f"metrics/{name}" for name in METRICS}
    assert {"/" + p for p in expected} <= paths
    assert "/" + EVENTS not in paths  # the run completed: nothing to report


def test_recording_id_depends_on_name_seed_and_dynamics() -> None:
    ids = {recording_id("a", 0, "ideal"), recording_id("a", 1, "ideal"), recording_id("a", 0, "contact"),
           recording_id("b", 0, "ideal")}
    assert len(ids) == 4
    assert recording_id("a", 0, "ideal") == recording_id("a", 0, "ideal")


def test_robots_every_step(rrd: Path, result: RunResult) -> None:
    times, rows = _column(rrd, ROBOTS, "Points2D:positions")
    assert len(rows) == SAMPLES
    assert all(len(row) == N for row in rows)
    np.testing.assert_allclose(np.asarray(rows), result.positions, rtol=1e-6, atol=1e-5)  # float32
    np.testing.assert_allclose(times, result.times, atol=1e-9)
    assert times[0] == 0.0 and times[-1] == pytest.approx(1.5, abs=1e-9)
    _, arrows = _column(rrd, VELOCITIES, "Arrows2D:origins")
    assert len(arrows) == SAMPLES and all(len(row) == N for row in arrows)
    # All robots stay active: one colour row, at t = 0, none of them grey.
    colour_times, colours = _column(rrd, ROBOTS, "Points2D:colors")
    assert list(colour_times) == [0.0] and len(colours[0]) == N
    (radii,) = _column(rrd, ROBOTS, "Points2D:radii", static=True)[1]
    assert radii == [pytest.approx(0.2)]


@pytest.mark.parametrize(("every", "expected"), [(1, SAMPLES), (10, 16), (7, 23)])
def test_record_every_thins_and_keeps_the_last_sample(
    result: RunResult, tmp_path: Path, every: int, expected: int
) -> None:
    path = write_rrd(result, tmp_path / "thin.rrd", record_every=every)
    series = [(ROBOTS, "Points2D:positions"), (REFERENCE, "Points2D:positions"),
              (REGION, "LineStrips2D:strips"), ("metrics/inside_fraction", "Scalars:scalars")]
    for entity, component in series:
        times, rows = _column(path, entity, component)
        assert len(rows) == expected, entity
        assert times[0] == 0.0 and times[-1] == pytest.approx(result.times[-1], abs=1e-9)
        np.testing.assert_allclose(np.diff(times[:-1]), every * 0.01, atol=1e-9)


def test_record_every_must_be_positive(result: RunResult, tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="record_every"):
        write_rrd(result, tmp_path / "x.rrd", record_every=0)


def test_region_boundary_follows_the_schedule(rrd: Path, result: RunResult) -> None:
    times, strips = _column(rrd, REGION, "LineStrips2D:strips")
    assert [len(s) for s in strips[:50]] == [1] * 50  # a disc up to t = 0.5 s
    assert [len(s) for s in strips[100:]] == [2] * (SAMPLES - 100)  # outer and inner after the blend
    first = np.asarray(strips[0][0])
    assert first.shape == (BOUNDARY_POINTS + 1, 2)
    np.testing.assert_allclose(np.linalg.norm(first - result.ref_positions[0], axis=1), 3.0, rtol=1e-6)
    outer, inner = (np.asarray(s) for s in strips[-1])
    np.testing.assert_allclose(np.linalg.norm(outer - result.ref_positions[-1], axis=1), 3.5, rtol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(inner - result.ref_positions[-1], axis=1), 1.0, rtol=1e-5)


def test_metrics_match_the_run(rrd: Path, result: RunResult) -> None:
    undefined = 0
    for name, series in result.metrics.items():
        times, values = _column(rrd, f"metrics/{name}", "Scalars:scalars")
        np.testing.assert_allclose(times, result.times, atol=1e-9, err_msg=name)  # one row per sample
        defined = np.isfinite(series)
        undefined += int(np.count_nonzero(~defined))
        # an undefined (NaN) sample is an empty row: the series is cleared there
        assert [len(v) for v in values] == defined.astype(int).tolist(), name
        logged = np.array([x for v in values for x in v], dtype=np.float64)
        np.testing.assert_array_equal(logged, series[defined], err_msg=name)
    assert undefined > 0  # this run has undefined samples (no merge: merge_time), so the NaN path is tested


def test_static_texts_and_walls(rrd: Path, result: RunResult) -> None:
    (meta,) = _column(rrd, METADATA, "TextDocument:text", static=True)[1]
    info = yaml.safe_load(meta[0])
    assert info["seed"] == 3
    assert info["dynamics"] == "ideal"
    assert info["status"] == "completed"
    assert set(info["versions"]) == {"swarm_mj", "mujoco", "rerun", "numpy"}
    (source,) = _column(rrd, SCENARIO_TEXT, "TextDocument:text", static=True)[1]
    assert source == [result.scenario.source]
    (half_sizes,) = _column(rrd, WALLS, "Boxes2D:half_sizes", static=True)[1]
    assert half_sizes == [pytest.approx([0.5, 2.0])]


def _content(path: Path) -> list[tuple[Any, ...]]:
    """Everything in the recording store except rerun's own row and chunk ids."""
    rows = []
    for chunk in RrdReader(path).stream():
        batch = chunk.to_record_batch()
        columns = tuple((name, batch.column(name).to_pylist()) for name in batch.schema.names
                        if name != "rerun.controls.RowId")
        rows.append((chunk.entity_path, chunk.is_static, columns))
    return sorted(rows, key=repr)


def test_same_run_gives_the_same_recording(result: RunResult, tmp_path: Path, rrd: Path) -> None:
    again = write_rrd(result, tmp_path / "again.rrd")
    assert RrdReader(again).recordings() == RrdReader(rrd).recordings()
    assert repr(_content(again)) == repr(_content(rrd))  # repr: NaN samples (undefined metrics) compare equal


def test_write_is_atomic_and_leaves_no_temporary_files(result: RunResult, tmp_path: Path) -> None:
    path = tmp_path / "out" / "run.rrd"
    path.parent.mkdir()
    path.write_bytes(b"old")
    write_rrd(result, path)
    assert [p.name for p in path.parent.iterdir()] == ["run.rrd"]
    assert temporaries(path.parent) == []
    assert RrdReader(path).recordings()


def test_two_recordings_of_one_run_compare_equal_with_the_rerun_cli(result: RunResult, tmp_path: Path,
                                                                    rrd: Path) -> None:
    """`rerun rrd compare` exits 0 for two runs with the same inputs (it failed on all-NaN series)."""
    cli = shutil.which("rerun", path=str(Path(sys.executable).parent)) or shutil.which("rerun")
    if cli is None:
        pytest.skip("no rerun command-line tool next to this Python")
    again = Simulation(parse_scenario(TEXT, "t.yaml"), dynamics="ideal").run()
    assert any(np.isnan(v).all() for v in again.metrics.values())  # the case that used to differ
    other = write_rrd(again, tmp_path / "again.rrd")
    done = subprocess.run([cli, "rrd", "compare", str(rrd), str(other)], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]


def test_interrupted_run_is_readable_and_says_why(tmp_path: Path) -> None:
    short = Simulation(parse_scenario(TEXT, "t.yaml"), dynamics="ideal", duration=0.5).run()
    short.status, short.message = "interrupted", "interrupted at t=0.500 s"
    path = write_rrd(short, tmp_path / "interrupted.rrd")
    times, texts = _column(path, EVENTS, "TextLog:text")
    assert texts == [["interrupted at t=0.500 s"]]
    assert times == pytest.approx([0.5])
    assert _column(path, EVENTS, "TextLog:level")[1] == [["WARN"]]
    assert len(_column(path, ROBOTS, "Points2D:positions")[1]) == 51
    (meta,) = _column(path, METADATA, "TextDocument:text", static=True)[1]
    assert yaml.safe_load(meta[0])["status"] == "interrupted"


def test_run_without_samples_is_readable(result: RunResult, tmp_path: Path) -> None:
    empty = dataclasses.replace(
        result, times=result.times[:0], positions=result.positions[:0], velocities=result.velocities[:0],
        ref_positions=result.ref_positions[:0], region=result.region[:0], active=result.active[:0],
        metrics={k: v[:0] for k, v in result.metrics.items()}, status="diverged",
        message="diverged at t=0.000 s: test")
    path = write_rrd(empty, tmp_path / "empty.rrd")
    assert _column(path, ROBOTS, "Points2D:positions")[1] == []
    assert _column(path, EVENTS, "TextLog:level")[1] == [["ERROR"]]


def test_inactive_robots_are_grey(result: RunResult, tmp_path: Path) -> None:
    from swarm_mj.outputs.figure import INACTIVE_RGBA, robot_colors

    active = result.active.copy()
    active[100:, 0] = False  # robot 0 drops out at t = 1.0 s
    path = write_rrd(dataclasses.replace(result, active=active), tmp_path / "grey.rrd")
    times, colours = _column(path, ROBOTS, "Points2D:colors")
    assert times == pytest.approx([0.0, 1.0])

    def packed(rgba: Any) -> int:
        r, g, b, a = (int(x) for x in rgba)
        return (r << 24) | (g << 16) | (b << 8) | a

    assert colours[0] == [packed(c) for c in robot_colors(N)]
    assert colours[1][0] == packed(INACTIVE_RGBA)
    assert colours[1][1:] == colours[0][1:]


def test_blueprint_shows_world_and_metrics_paused_where_rerun_allows(rrd: Path) -> None:
    reader = RrdReader(rrd)
    origins, paused, timelines = set(), False, []
    for chunk in reader.stream(store=reader.blueprints()[0]):
        batch = chunk.to_record_batch()
        if "ViewBlueprint:space_origin" in batch.schema.names:
            origins.update(o[0] for o in batch.column("ViewBlueprint:space_origin").to_pylist())
        if chunk.entity_path == "/time_panel":
            paused |= "TimePanelBlueprint:play_state" in batch.schema.names
            if "TimePanelBlueprint:timeline" in batch.schema.names:
                timelines += [t[0] for t in batch.column("TimePanelBlueprint:timeline").to_pylist()]
    assert {"world", "metrics"} <= origins
    assert timelines == [TIMELINE]  # the panel opens on simulated time
    # rerun-sdk 0.41-0.45 store "paused" in the blueprint; 0.46 has no such field.
    assert paused == TIME_PANEL_HAS_PLAY_STATE


def _blueprint_views(path: Path) -> dict[str, dict[str, Any]]:
    """Each view of the stored blueprint: its class, name, contents, y range and 2-D bounds."""
    reader = RrdReader(path)
    views: dict[str, dict[str, Any]] = {}
    for chunk in reader.stream(store=reader.blueprints()[0]):
        parts = chunk.entity_path.strip("/").split("/")
        if parts[0] != "view":
            continue
        view = views.setdefault(parts[1], {})
        batch = chunk.to_record_batch()
        for column, key in [("ViewBlueprint:class_identifier", "class"),
                            ("ViewBlueprint:display_name", "name"), ("ViewContents:query", "contents"),
                            ("ScalarAxis:range", "y_range"), ("VisualBounds2D:range", "bounds"),
                            ("PlotLegend:visible", "legend"), ("ViewBlueprint:space_origin", "origin")]:
            if column in batch.schema.names:
                value = batch.column(column).to_pylist()[0]
                view[key] = value[0] if key not in ("contents",) and len(value) == 1 else value
    return views


def test_blueprint_plots_metrics_by_kind_on_ranges_that_hold_them(rrd: Path, result: RunResult) -> None:
    from swarm_mj.outputs.record import FRACTION_VIEWS, Y_RANGE_AFTER

    views = _blueprint_views(rrd)
    plots = [v for v in views.values() if v.get("class") == "TimeSeries"]
    assert len(plots) > 1
    plotted = [m.removeprefix("metrics/") for v in plots for m in v["contents"]]
    assert len(plotted) == len(set(plotted))  # each metric in one plot
    assert set(plotted) == set(result.metrics) - SINGLE_INSTANTS  # single instants: in the run's text
    after = result.times >= Y_RANGE_AFTER
    for view in plots:
        names = [m.removeprefix("metrics/") for m in view["contents"]]
        if "y_range" not in view:  # only a plot with no finite sample has no range of its own
            assert all(not np.isfinite(result.metrics[n][after]).any() for n in names)
            continue
        lo, hi = view["y_range"]
        assert lo < hi
        for name in (m.removeprefix("metrics/") for m in view["contents"]):
            values = result.metrics[name][after]
            values = values[np.isfinite(values)]
            if view["name"] in FRACTION_VIEWS and name != "mean_sq_radius":
                assert lo <= 0.0 and hi >= 1.0, view["name"]
            elif view["name"] not in FRACTION_VIEWS:
                assert np.all((values >= lo) & (values <= hi)), (view["name"], name)
        assert view["legend"] == (len(view["contents"]) > 1)  # a lone series is named by the title


def test_blueprint_world_view_frames_the_whole_run(rrd: Path, result: RunResult) -> None:
    (world,) = [v for v in _blueprint_views(rrd).values() if v.get("origin") == "world"]
    assert world["class"] == "2D"
    x0, x1 = world["bounds"]["x_range"]
    y0, y1 = world["bounds"]["y_range"]
    for points in (result.positions.reshape(-1, 2), result.ref_positions):
        assert np.all((points[:, 0] > x0) & (points[:, 0] < x1) & (points[:, 1] > y0) & (points[:, 1] < y1))
    wall = result.scenario.walls[0]
    assert x1 >= wall.center[0] + wall.size[0] / 2  # the wall far ahead is in frame


def test_follow_view_is_centred_on_the_reference_and_holds_the_region(rrd: Path, result: RunResult) -> None:
    from swarm_mj.outputs.record import FOLLOW

    (view,) = [v for v in _blueprint_views(rrd).values() if v.get("origin") == FOLLOW]
    assert view["class"] == "2D" and view["contents"] == ["world/**"]  # the world, seen from p_r
    times, translations = _column(rrd, FOLLOW, "Transform3D:translation")
    np.testing.assert_allclose(times, result.times, atol=1e-9)
    translations = np.asarray(translations).reshape(-1, 3)  # one per row
    np.testing.assert_allclose(translations[:, :2], result.ref_positions, rtol=1e-6, atol=1e-5)
    np.testing.assert_array_equal(translations[:, 2], 0.0)
    (x0, x1), (y0, y1) = view["bounds"]["x_range"], view["bounds"]["y_range"]
    outer, _, _ = region_boundaries(result.region, result.ref_positions)
    rel = outer - result.ref_positions[:, None, :]  # (T, P, 2), relative to p_r
    assert np.all((rel[..., 0] > x0) & (rel[..., 0] < x1) & (rel[..., 1] > y0) & (rel[..., 1] < y1))


def test_reference_region_and_walls_stand_out_on_the_dark_viewer(rrd: Path) -> None:
    """The viewer's background is near black: what the paper figure draws in black is light here."""
    for entity, component in [(REFERENCE, "Points2D:colors"), (REGION, "LineStrips2D:colors"),
                              (WALLS, "Boxes2D:colors")]:
        (colours,) = _column(rrd, entity, component, static=True)[1]
        for packed in colours:
            r, g, b = (packed >> 24) & 255, (packed >> 16) & 255, (packed >> 8) & 255
            assert 0.2126 * r + 0.7152 * g + 0.0722 * b > 128, entity  # relative luminance, 0-255


def test_legend_goes_where_the_data_leaves_room() -> None:
    from types import SimpleNamespace

    from swarm_mj.outputs.record import legend_corner

    t = np.linspace(0.0, 10.0, 201)
    falling = SimpleNamespace(times=t, metrics={"e": 1.0 - t / 10.0})
    rising = SimpleNamespace(times=t, metrics={"e": t / 10.0})
    assert legend_corner([falling], ("e",), (0.0, 1.0), 2) == "RightTop"  # the preferred corner is free
    assert legend_corner([rising], ("e",), (0.0, 1.0), 2) == "LeftTop"  # it rises into the top right
    high = SimpleNamespace(times=t, metrics={"e": np.full_like(t, 0.95)})  # along the top
    assert legend_corner([high], ("e",), (0.0, 1.0), 2) == "RightBottom"


def test_the_size_estimate_guarding_a_full_disk_is_near_the_real_size(result: RunResult, rrd: Path) -> None:
    # _check_room refuses a write when the free space is below half the estimate, so the estimate
    # must not exceed twice the real size (or a write that fits would be refused).
    from swarm_mj.outputs.record import estimated_bytes

    real = rrd.stat().st_size
    assert 0.5 * real <= estimated_bytes(result) <= 2.0 * real

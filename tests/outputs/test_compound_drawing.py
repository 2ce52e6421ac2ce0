"""Compound regions in a run: stored per sample, drawn in the figure and recorded as their own
boundaries (points on the region's zero level), replayed for a run loaded from arrays."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyarrow as pa
import pytest
from rerun.chunk import RrdReader

from swarm_mj import parse_scenario
from swarm_mj.geometry import regions
from swarm_mj.outputs.arrays import load_run, save_run
from swarm_mj.outputs.figure import draw_figure, region_objects
from swarm_mj.outputs.record import REGION, TIMELINE, write_rrd
from swarm_mj.run.loop import RunResult, Simulation

# Six robots for 1 s: a circle, then (blended from t = 0.3 s to 0.6 s) a union of two discs.
TEXT = """
robots: {count: 6, radius: 0.2}
initial: {size: [6.0, 6.0], speed_max: 0.5, min_separation: 1.0}
reference: {velocity: [1.0, 0.0]}
regions:
  - {start: 0.0, shape: circle, radius: 3.0}
  - start: 0.3
    blend: 0.3
    shape: union
    smooth: 0.5
    of:
      - {shape: circle, radius: 2.0, center: [-1.5, 0.0]}
      - {shape: box, size: [3.0, 2.0], center: [1.5, 0.0], angle: 30.0}
simulation: {duration: 1.0}
"""


@pytest.fixture(scope="module")
def result() -> RunResult:
    return Simulation(parse_scenario(TEXT, "t.yaml"), dynamics="ideal").run()


def _on_boundary(region: regions.Region, ref: np.ndarray, pts: np.ndarray) -> float:
    """Largest |signed distance| of world points from the region about ``ref``, m."""
    return float(np.max(np.abs(regions.distance(region, pts - ref[None, :])[0])))


def test_run_keeps_each_sample_s_region(result: RunResult) -> None:
    shapes = result.group_shapes
    assert shapes is not None and len(shapes) == len(result.times)
    assert regions.is_basic(shapes[0][0])  # the circle up to t = 0.3 s
    assert isinstance(shapes[45][0], regions.Blend)
    final = shapes[-1][0]
    assert isinstance(final, regions.Compound)
    # the 5-column arrays hold its bounding circle
    np.testing.assert_allclose(result.region[-1], [regions.reach(final)] * 2 + [0.0, 0.0, 0.0])


def test_a_run_loaded_from_arrays_replays_the_same_regions(result: RunResult, tmp_path: Path) -> None:
    run = load_run(save_run(result, tmp_path / "run.npz"))
    assert region_objects(run) == result.group_shapes


def test_figure_draws_the_compound_boundary(result: RunResult, tmp_path: Path,
                                            monkeypatch: pytest.MonkeyPatch) -> None:
    pytest.importorskip("matplotlib")
    import matplotlib.pyplot as plt

    kept: list = []
    monkeypatch.setattr(plt, "close", lambda fig=None: kept.append(fig))
    draw_figure(result, tmp_path / "fig.png", panel_times=[0.0, 1.0])
    fig = kept[0]
    last_k = len(result.times) - 1
    region, ref = result.group_shapes[last_k][0], result.ref_positions[last_k]
    dashed = [ln for ln in fig.axes[1].lines if ln.get_linestyle() == "--"]
    pts = np.concatenate([ln.get_xydata() for ln in dashed])
    assert len(pts) > 50
    lo, hi = regions.bounding_box(region)
    assert _on_boundary(region, ref, pts) < float(np.max(hi - lo)) / 160
    plt.close(fig)


def test_recording_holds_the_compound_boundary(result: RunResult, tmp_path: Path) -> None:
    path = write_rrd(result, tmp_path / "run.rrd")
    tables = [pa.Table.from_batches([c.to_record_batch()]) for c in RrdReader(path).stream()
              if c.entity_path == "/" + REGION and not c.is_static]
    tables.sort(key=lambda t: t.column(TIMELINE)[0].value)
    strips = [row for t in tables if "LineStrips2D:strips" in t.column_names
              for row in t.column("LineStrips2D:strips").to_pylist()]
    assert len(strips) == len(result.times)
    first = np.concatenate([np.asarray(s) for s in strips[0]])
    np.testing.assert_allclose(np.linalg.norm(first - result.ref_positions[0], axis=1), 3.0, rtol=1e-5)
    k = len(result.times) - 1
    last = np.concatenate([np.asarray(s) for s in strips[k]])
    region = result.group_shapes[k][0]
    lo, hi = regions.bounding_box(region)
    assert _on_boundary(region, result.ref_positions[k], last) < float(np.max(hi - lo)) / 160


def test_video_frame_draws_the_compound_boundary(result: RunResult) -> None:
    from swarm_mj.outputs.video import draw_frame

    k = len(result.times) - 1
    centre, scale = result.ref_positions[k], 40.0
    frame = draw_frame(result, k, centre, 400, 300, scale)
    dark = np.argwhere(np.all(frame == 0, axis=2))  # the boundary is stamped in black
    assert len(dark) > 50
    xy = np.stack([centre[0] + (dark[:, 1] - 200) / scale, centre[1] + (150 - dark[:, 0]) / scale], axis=1)
    region = result.group_shapes[k][0]
    # within two pixels of the region's boundary (dots are stamped a pixel wide)
    assert _on_boundary(region, centre, xy) < 2.5 / scale


def test_the_size_estimate_counts_the_compound_outlines(result: RunResult, tmp_path: Path) -> None:
    from swarm_mj.outputs.record import estimated_bytes

    # at most twice the real size, or a write that fits would be refused as a full disk (as in
    # test_record); the outlines are most of this file, and an estimate that counts only the
    # 65-point ellipses read 0.57 of it
    path = write_rrd(result, tmp_path / "size.rrd")
    real = path.stat().st_size
    assert 0.8 * real <= estimated_bytes(result) <= 2.0 * real

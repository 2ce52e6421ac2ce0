"""The paper-style figure (needs the optional matplotlib)."""

from __future__ import annotations

import struct
import sys
from pathlib import Path

import numpy as np
import pytest
from fixture_texts import ring_run

from swarm_mj import parse_scenario
from swarm_mj.outputs.arrays import load_run, save_run
from swarm_mj.outputs.figure import DPI, FIGSIZE, TRAIL_SECONDS, draw_figure
from swarm_mj.run.loop import RunResult, Simulation

TEXT = ring_run("figure_test", wall_x=9.0)


@pytest.fixture(scope="module")
def result() -> RunResult:
    return Simulation(parse_scenario(TEXT, "t.yaml"), dynamics="ideal").run()


@pytest.fixture
def mpl() -> None:
    pytest.importorskip("matplotlib")


def png_size(path: Path) -> tuple[int, int]:
    """Width and height from a PNG's IHDR chunk."""
    head = path.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n" and head[12:16] == b"IHDR"
    width, height = struct.unpack(">II", head[16:24])
    return width, height


def test_figure_size(mpl: None, result: RunResult, tmp_path: Path) -> None:
    path = draw_figure(result, tmp_path / "fig.png")
    assert png_size(path) == (round(FIGSIZE[0] * DPI), round(FIGSIZE[1] * DPI))
    small = draw_figure(result, tmp_path / "small.png", dpi=40)
    assert png_size(small) == (round(FIGSIZE[0] * 40), round(FIGSIZE[1] * 40))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig.png", "small.png"]  # no temporaries left


def test_figure_from_a_saved_run(mpl: None, result: RunResult, tmp_path: Path) -> None:
    run = load_run(save_run(result, tmp_path / "run.npz"))
    path = draw_figure(run, tmp_path / "again.png", panel_times=[0.2, 1.4])
    assert png_size(path)[0] == round(FIGSIZE[0] * DPI)


def test_panel_times_outside_the_run_are_refused(mpl: None, result: RunResult, tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="outside the run"):
        draw_figure(result, tmp_path / "bad.png", panel_times=[0.5, 9.0])


def test_missing_matplotlib_is_a_clear_error(
    result: RunResult, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # makes `import matplotlib` fail
    with pytest.raises(RuntimeError, match=r"pip install 'swarm_mj\[plot\]'"):
        draw_figure(result, tmp_path / "fig.png")


def test_robots_are_drawn_where_they_are_in_metres(
    mpl: None, result: RunResult, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # Keep the figure open after it is saved to map metres to pixels with matplotlib's own transform,
    # then read the PNG back: at each robot's position, in each panel, the pixel has that robot's
    # colour; far from every robot no robot colour appears; the axes are in metres, equal in x and y
    # and on one scale for all panels.
    import matplotlib.pyplot as plt

    from swarm_mj.outputs.figure import run_colors

    kept: list = []
    close = plt.close
    monkeypatch.setattr(plt, "close", lambda fig=None: kept.append(fig))
    times = [0.0, 0.7, 1.5]
    path = draw_figure(result, tmp_path / "fig.png", panel_times=times)
    fig = kept[0]
    try:
        img = plt.imread(str(path))[:, :, :3]  # (H, W, 3) in [0, 1]
        height = img.shape[0]
        colours = run_colors(result.scenario, result.positions.shape[1])[:, :3] / 255.0
        axes = [ax for ax in fig.axes if ax.get_visible()]
        assert len(axes) == len(times)
        scales = []
        for ax, t in zip(axes, times, strict=True):
            k = int(np.argmin(np.abs(result.times - t)))
            assert ax.get_title() == f"t = {result.times[k]:.1f} s"
            assert ax.get_xlabel() == "x (m)" and ax.get_ylabel() == "y (m)"
            p = result.positions[k]
            (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
            assert np.all((p[:, 0] > x0) & (p[:, 0] < x1) & (p[:, 1] > y0) & (p[:, 1] < y1))
            origin = ax.transData.transform((0.0, 0.0))
            per_metre = ax.transData.transform((1.0, 1.0)) - origin  # pixels per metre, x and y
            assert per_metre[0] == pytest.approx(per_metre[1], rel=1e-6)  # equal aspect
            scales.append(per_metre[0])
            ref = result.ref_positions[k]
            for i, xy in enumerate(p):
                if np.linalg.norm(xy - ref) < 0.5:
                    continue  # the reference marker is drawn over the robots
                col, row = ax.transData.transform(xy)
                pixel = img[int(round(height - row)), int(round(col))]
                np.testing.assert_allclose(pixel, colours[i], atol=0.03, err_msg=f"robot {i} at t={t}")
            # a point 1.5 m from every robot and off the trails shows no robot's colour
            grid = np.stack(np.meshgrid(np.linspace(x0, x1, 40), np.linspace(y0, y1, 40)), -1).reshape(-1, 2)
            k0 = int(np.searchsorted(result.times, result.times[k] - TRAIL_SECONDS))
            trail = result.positions[k0 : k + 1].reshape(-1, 2)
            clear = grid[np.min(np.linalg.norm(grid[:, None] - trail[None], axis=2), axis=1) > 1.5]
            assert len(clear) > 100
            for xy in clear:
                col, row = ax.transData.transform(xy)
                pixel = img[int(round(height - row)), int(round(col))]
                assert np.min(np.abs(pixel[None, :] - colours).max(axis=1)) > 0.03
        assert max(scales) == pytest.approx(min(scales), rel=1e-6)  # one scale for every panel
    finally:
        close(fig)


def test_a_saved_run_keeps_its_scenarios_figure_times_for_the_figure_command(
    mpl: None, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """`swarm-mj figure RUN.npz` draws the panels `run --figure` drew: the scenario's
    figure_times (those the run reached), not four evenly spaced ones."""
    import swarm_mj.outputs.figure as figure_module
    from swarm_mj.cli.commands import main

    sc = parse_scenario(TEXT + "figure_times: [0.0, 0.4, 1.1, 1.5]\n", "t.yaml")
    run = tmp_path / "run.npz"
    save_run(Simulation(sc, dynamics="ideal", duration=1.2).run(), run)  # shortened, as --duration does
    assert load_run(run).scenario.figure_times == (0.0, 0.4, 1.1, 1.5)
    drawn: list = []
    monkeypatch.setattr(figure_module, "draw_figure", lambda r, path, times: drawn.append(times) or path)
    assert main(["figure", str(run), "-o", str(tmp_path / "f.png")]) == 0
    assert main(["figure", str(run), "-o", str(tmp_path / "g.png"), "--panel-times", "0.2,0.6"]) == 0
    assert drawn == [[0.0, 0.4, 1.1], [0.2, 0.6]]  # 1.5 s lies beyond the shortened run

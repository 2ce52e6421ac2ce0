"""The paper-style figure (needs the optional matplotlib)."""

from __future__ import annotations

import struct
import sys
from pathlib import Path

import pytest
from fixture_texts import ring_run

from swarm_mj import parse_scenario
from swarm_mj.arrays import load_run, save_run
from swarm_mj.figure import DPI, FIGSIZE, draw_figure
from swarm_mj.sim import RunResult, Simulation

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

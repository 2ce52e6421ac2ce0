"""benchmarks/fill_time.py, which set narrow_space_10k's holds: it reads a formation as filled exactly
when its largest empty circle comes, and stays, under the bound."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np

from swarm_mj.geometry import regions
from swarm_mj.metrics import coverage
from swarm_mj.outputs.arrays import FORMAT_VERSION

TOOL = Path(__file__).resolve().parents[2] / "benchmarks" / "fill_time.py"
spec = importlib.util.spec_from_file_location("fill_time", TOOL)
assert spec is not None and spec.loader is not None
fill_time = importlib.util.module_from_spec(spec)
spec.loader.exec_module(fill_time)

RADIUS = 10.0  # m


def _lattice(spacing: float) -> np.ndarray:
    """A hexagonal lattice of pitch ``spacing`` clipped to the circle, (N, 2) m."""
    k = np.arange(-40, 41)
    i, j = np.meshgrid(k, k)
    p = np.stack([spacing * (i + 0.5 * j), spacing * np.sqrt(3.0) / 2.0 * j], axis=-1).reshape(-1, 2)
    return p[np.hypot(p[:, 0], p[:, 1]) <= RADIUS - 0.3 * spacing]


def _save(path: Path, frames: list[np.ndarray], dt: float) -> None:
    """A file in `swarm-mj run --save`'s format (``arrays.load_run`` reads it) of a still circle of
    RADIUS at the origin."""
    n = max(len(f) for f in frames)
    positions = np.full((len(frames), n, 2), 1e3)  # the unused rows: inactive robots
    active = np.zeros((len(frames), n), dtype=bool)
    for k, f in enumerate(frames):
        positions[k, : len(f)], active[k, : len(f)] = f, True
    np.savez(path, format_version=np.int64(FORMAT_VERSION), times=dt * np.arange(len(frames)),
             positions=positions, velocities=np.zeros_like(positions), active=active,
             region=np.tile([RADIUS, RADIUS, 0.0, 0.0, 0.0], (len(frames), 1)),
             ref_positions=np.zeros((len(frames), 2)), walls=np.zeros((0, 4)), robot_radius=np.float64(0.2),
             scenario_name=np.str_("still_circle"), seed=np.int64(0), status=np.str_("completed"),
             message=np.str_(""), summary=np.str_("{}"))


def test_a_lattice_is_filled_at_once_and_a_half_empty_circle_when_it_fills(tmp_path):
    full = _lattice(1.0)
    half = full[full[:, 0] < 0.0]  # the right half empty: an empty circle of about RADIUS
    circle = regions.circle(RADIUS)
    assert coverage.largest_empty_circle(circle, full) < 1.3
    assert coverage.largest_empty_circle(circle, half) > 3.0

    run = tmp_path / "run.npz"
    _save(run, [half] * 4 + [full] * 6, dt=0.5)  # t = 0 .. 4.5 s; filled from t = 2.0 s
    assert fill_time.fill_time(str(run), complete=0.0, until=4.5, every=0.5, bound=1.8) == 2.0
    assert fill_time.fill_time(str(run), complete=2.5, until=4.5, every=0.5, bound=1.8) == 0.0
    # half empty to the end: never filled; filled, then half empty again: not filled either
    assert fill_time.fill_time(str(run), complete=0.0, until=1.5, every=0.5, bound=1.8) is None
    _save(run, [full] * 3 + [half] * 3 + [full] * 2, dt=0.5)
    assert fill_time.fill_time(str(run), complete=0.0, until=3.5, every=0.5, bound=1.8) == 3.0
    assert fill_time.fill_time(str(run), complete=0.0, until=2.5, every=0.5, bound=1.8) is None


def test_the_bound_is_the_one_given(tmp_path):
    full = _lattice(1.0)
    holed = full[np.hypot(full[:, 0], full[:, 1]) > 0.5]  # one robot missing: a hole of 2 spacings
    hole = coverage.largest_empty_circle(regions.circle(RADIUS), holed)
    assert 1.9 < hole < 2.1
    run = tmp_path / "run.npz"
    _save(run, [holed] * 4, dt=0.5)
    assert fill_time.fill_time(str(run), complete=0.0, until=1.5, every=0.5, bound=1.8) is None
    assert fill_time.fill_time(str(run), complete=0.0, until=1.5, every=0.5, bound=2.2) == 0.0

"""Wall geometry shared by the metrics and the comparison. Pure numpy."""

from __future__ import annotations

from collections.abc import Sequence
from typing import cast

import numpy as np
from numpy.typing import NDArray

from swarm_mj.scenario.schema import WallConfig
from swarm_mj.types import FloatArray


def wall_bounds(walls: Sequence[WallConfig]) -> tuple[FloatArray, FloatArray]:
    """Lower-left and upper-right corners of each wall, (W, 2) each, m."""
    centre = np.array([w.center for w in walls], dtype=np.float64).reshape(-1, 2)
    half = np.array([w.size for w in walls], dtype=np.float64).reshape(-1, 2) / 2
    return centre - half, centre + half


def inside_walls(p: FloatArray, lo: FloatArray, hi: FloatArray) -> NDArray[np.bool_]:
    """Whether each point of p (..., 2) lies strictly inside each wall: (..., W)."""
    q = p[..., None, :]
    return cast(NDArray[np.bool_], np.all((q > lo) & (q < hi), axis=-1))  # np.all(axis=): Any

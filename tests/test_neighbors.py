from __future__ import annotations

import numpy as np
import pytest

from swarm_mj.neighbors import pairs_dense, pairs_grid


def _as_set(i, j):
    return set(zip(i.tolist(), j.tolist(), strict=True))


@pytest.mark.parametrize("n, d, spread", [(2, 1.0, 1.0), (50, 1.5, 10.0), (500, 1.0, 20.0), (300, 5.0, 3.0)])
def test_grid_pairs_equal_dense_pairs(n, d, spread):
    p = np.random.default_rng(n).uniform(-spread, spread, (n, 2))
    dense = _as_set(*pairs_dense(p, d))
    grid = _as_set(*pairs_grid(p, d))
    assert grid == dense
    assert all(a < b for a, b in grid)


def test_pairs_at_exactly_the_range_are_neighbours():
    p = np.array([[0.0, 0.0], [1.5, 0.0], [10.0, 0.0]])
    assert _as_set(*pairs_grid(p, 1.5)) == {(0, 1)}
    assert _as_set(*pairs_dense(p, 1.5)) == {(0, 1)}

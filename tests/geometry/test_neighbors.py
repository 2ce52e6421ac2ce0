from __future__ import annotations

import numpy as np
import pytest

from swarm_mj.geometry.neighbors import pairs_dense, pairs_grid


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


@pytest.mark.parametrize("k, n, cell", [(3000, 800, 1.0), (40000, 60, 0.5), (50, 5, 0.1)])
def test_nearest_distance_is_exact(k, n, cell):
    from swarm_mj.geometry.neighbors import nearest_distance

    rng = np.random.default_rng(k)
    points, sites = rng.uniform(-20, 20, (k, 2)), rng.uniform(-20, 20, (n, 2))
    dense = np.sqrt(((points[:, None] - sites[None]) ** 2).sum(-1)).min(axis=1)
    np.testing.assert_allclose(nearest_distance(points, sites, cell), dense, atol=1e-9)

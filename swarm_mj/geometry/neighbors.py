"""Neighbour sets N_i = {j : ||p_i - p_j|| <= d} (paper §3.2) as lists of unordered pairs.

Pure numpy. Small swarms use the dense O(N^2) distance matrix, which is fastest there; large ones
use a uniform grid of cell size d, which is O(N k) in time and memory for k neighbours per robot.
Both return the same pairs (tests check it).
"""

from __future__ import annotations

from typing import cast

import numpy as np

from swarm_mj.types import FloatArray, IntArray

# Below this many robots the dense distance matrix beats the grid's sorting and bookkeeping.
DENSE_MAX_ROBOTS = 400

# Half stencil of neighbouring cells: each unordered pair of cells is visited once.
_HALF_STENCIL = ((0, 0), (1, -1), (1, 0), (1, 1), (0, 1))


def pairs_dense(p: FloatArray, d: float) -> tuple[IntArray, IntArray]:
    """All pairs i < j with ||p_i - p_j|| <= d, from the full distance matrix. p: (N, 2)."""
    diff = p[:, None, :] - p[None, :, :]
    dist2 = np.einsum("ijk,ijk->ij", diff, diff)
    i, j = np.nonzero(np.triu(dist2 <= d * d, k=1))
    return i.astype(np.int64), j.astype(np.int64)


def pairs_grid(p: FloatArray, d: float) -> tuple[IntArray, IntArray]:
    """All pairs i < j with ||p_i - p_j|| <= d, through a uniform grid of cell size d. p: (N, 2)."""
    n = len(p)
    if n < 2:
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty
    cells = np.floor((p - p.min(axis=0)) / d).astype(np.int64)  # (N, 2), >= 0
    rows = int(cells[:, 1].max()) + 3  # padding so that offsets never wrap into another column
    key = (cells[:, 0] + 1) * rows + (cells[:, 1] + 1)  # (N,)
    order = np.argsort(key, kind="stable")
    sorted_key = key[order]
    ii: list[IntArray] = []
    jj: list[IntArray] = []
    for ox, oy in _HALF_STENCIL:
        target = sorted_key + ox * rows + oy
        lo = np.searchsorted(sorted_key, target, side="left")
        hi = np.searchsorted(sorted_key, target, side="right")
        if ox == 0 and oy == 0:
            lo = np.arange(n) + 1  # same cell: only later entries, so each pair once
        count = np.maximum(hi - lo, 0)
        total = int(count.sum())
        if total == 0:
            continue
        a = np.repeat(np.arange(n), count)  # index into sorted order
        start = np.repeat(lo - np.cumsum(count) + count, count)
        b = start + np.arange(total)
        ii.append(order[a])
        jj.append(order[b])
    if not ii:
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty
    i = np.concatenate(ii)
    j = np.concatenate(jj)
    diff = p[i] - p[j]
    keep = np.einsum("ij,ij->i", diff, diff) <= d * d
    i, j = i[keep], j[keep]
    lo_idx, hi_idx = np.minimum(i, j), np.maximum(i, j)
    return lo_idx, hi_idx


def neighbor_pairs(p: FloatArray, d: float) -> tuple[IntArray, IntArray]:
    """Unordered neighbour pairs (i, j), i < j, within distance d; the method is chosen by size."""
    if len(p) <= DENSE_MAX_ROBOTS:
        return pairs_dense(p, d)
    return pairs_grid(p, d)


def nearest_distance(points: FloatArray, sites: FloatArray, cell: float) -> FloatArray:
    """Distance from each point (K, 2) to its nearest site (N, 2), exactly, without a (K, N) array.

    Sites are binned into square cells of side ``cell``; each point looks at the 3 x 3 cells around
    it. A nearest site found there within ``cell`` is the true nearest (anything outside the block is
    farther than ``cell``); the few points without one fall back to a dense search.
    """
    if len(sites) == 0:
        return np.full(len(points), np.inf)
    if len(points) * len(sites) <= 2_000_000:
        d2 = (np.einsum("kc,kc->k", points, points)[:, None] - 2.0 * points @ sites.T
              + np.einsum("nc,nc->n", sites, sites)[None, :])
        return cast(FloatArray, np.sqrt(np.maximum(np.min(d2, axis=1), 0.0)))  # einsum made d2 Any
    origin = np.minimum(points.min(axis=0), sites.min(axis=0))
    site_cells = np.floor((sites - origin) / cell).astype(np.int64)
    point_cells = np.floor((points - origin) / cell).astype(np.int64)
    rows = int(max(site_cells[:, 1].max(), point_cells[:, 1].max())) + 3
    site_key = (site_cells[:, 0] + 1) * rows + (site_cells[:, 1] + 1)
    order = np.argsort(site_key, kind="stable")
    sorted_key = site_key[order]
    point_key = (point_cells[:, 0] + 1) * rows + (point_cells[:, 1] + 1)
    best = np.full(len(points), np.inf)
    for ox in (-1, 0, 1):
        for oy in (-1, 0, 1):
            target = point_key + ox * rows + oy
            lo = np.searchsorted(sorted_key, target, side="left")
            count = np.searchsorted(sorted_key, target, side="right") - lo
            total = int(count.sum())
            if total == 0:
                continue
            has = np.flatnonzero(count)
            which = np.repeat(has, count[has])  # ascending: each point's candidates are contiguous
            start = np.cumsum(count) - count
            site = order[np.repeat(lo[has] - start[has], count[has]) + np.arange(total)]
            diff = points[which] - sites[site]
            dist2 = np.einsum("kc,kc->k", diff, diff)
            # the nearest candidate of each point: a segmented minimum (ufunc.at is far slower)
            seg = np.minimum.reduceat(dist2, start[has])
            best[has] = np.minimum(best[has], np.sqrt(seg))
    far = np.flatnonzero(best > cell)
    for chunk in np.array_split(far, max(1, len(far) * len(sites) // 1_000_000)):
        if len(chunk):  # dense, in chunks of about a million distances
            best[chunk] = nearest_distance(points[chunk], sites, cell)
    return best

"""The random initial state of a scenario, drawn from its seed. Pure numpy."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from swarm_mj.scenario.schema import Scenario
from swarm_mj.types import FloatArray


class InitialState(NamedTuple):
    """Attributes:
    positions: (N, 2), m.
    velocities: (N, 2), m/s.
    tau: Disturbance factors tau_i of the paper's w_i, (N,).
    """

    positions: FloatArray
    velocities: FloatArray
    tau: FloatArray


def sample_initial_state(scenario: Scenario, seed: int | None = None) -> InitialState:
    """Positions uniform in each group's start area with a minimum separation, velocities uniform
    per axis.

    Positions are drawn in batches and a candidate is kept when it is at least the group's
    ``min_separation`` from every robot kept so far, of any group (random sequential adsorption), so
    the state depends only on the seed. Groups are drawn in file order, then the velocities group by
    group, then tau. The loader refuses areas too small for this to finish.
    """
    rng = np.random.default_rng(scenario.seed if seed is None else seed)
    groups = scenario.group_list()
    seps = [max(g.initial.min_separation, 2.0 * scenario.robots.radius) for g in groups]
    # A candidate only needs checking against robots in its own and the 8 surrounding cells of side
    # >= every separation: the same decisions as comparing with every kept robot, in O(1) each.
    cell = max(max(seps), 1e-9)
    cells: dict[tuple[int, int], list[int]] = {}
    kept: list[tuple[float, float]] = []
    for group, sep in zip(groups, seps, strict=True):
        init = group.initial
        lo = np.asarray(init.center) - 0.5 * np.asarray(init.size)
        target = len(kept) + group.count
        while len(kept) < target:
            batch = lo + rng.uniform(0.0, 1.0, (max(64, group.count), 2)) * np.asarray(init.size)
            for x, y in batch.tolist():
                if len(kept) == target:
                    break
                cx, cy = int(np.floor(x / cell)), int(np.floor(y / cell))
                near = (
                    j for dx in (-1, 0, 1) for dy in (-1, 0, 1) for j in cells.get((cx + dx, cy + dy), ())
                )
                if all((kept[j][0] - x) ** 2 + (kept[j][1] - y) ** 2 >= sep * sep for j in near):
                    cells.setdefault((cx, cy), []).append(len(kept))
                    kept.append((x, y))
    positions = np.array(kept, dtype=np.float64).reshape(-1, 2)
    velocities = np.concatenate(
        [rng.uniform(-g.initial.speed_max, g.initial.speed_max, (g.count, 2)) for g in scenario.group_list()]
    )
    tau = rng.uniform(0.0, 1.0, scenario.robots.count)
    return InitialState(positions=positions, velocities=velocities, tau=tau)

"""The random initial state of a scenario, drawn from its seed. Pure numpy."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from swarm_mj.config import Scenario

FloatArray = NDArray[np.float64]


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
    kept = np.zeros((0, 2))
    for group in scenario.group_list():
        init = group.initial
        sep = max(init.min_separation, 2.0 * scenario.robots.radius)
        lo = np.asarray(init.center) - 0.5 * np.asarray(init.size)
        target = len(kept) + group.count
        while len(kept) < target:
            batch = lo + rng.uniform(0.0, 1.0, (max(64, group.count), 2)) * np.asarray(init.size)
            for q in batch:
                if len(kept) == target:
                    break
                if len(kept) == 0 or np.min(np.sum((kept - q) ** 2, axis=1)) >= sep * sep:
                    kept = np.vstack([kept, q])
    velocities = np.concatenate([
        rng.uniform(-g.initial.speed_max, g.initial.speed_max, (g.count, 2)) for g in scenario.group_list()
    ])
    tau = rng.uniform(0.0, 1.0, scenario.robots.count)
    return InitialState(positions=kept, velocities=velocities, tau=tau)

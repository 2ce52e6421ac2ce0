"""Resource budgets: what a scenario asks of the machine (physics steps, RBF centres, walls, memory)
against :data:`swarm_mj.files.inputs.LIMITS`, refused before any run.
"""

from __future__ import annotations

import functools
import math

from swarm_mj.files.inputs import (
    LIMITS,
)
from swarm_mj.scenario.convert import Converter
from swarm_mj.scenario.schema import Scenario


def check_limits(s: Scenario, conv: Converter, where: tuple[str | int, ...] | None = None) -> None:
    """What the scenario asks for against :data:`swarm_mj.files.inputs.LIMITS` (steps, centres, walls,
    memory). ``where`` names the key to blame for the run's length (a flag such as --duration)."""
    sim = s.simulation
    length: tuple[str | int, ...] = ("simulation", "duration") if where is None else where
    steps = sim.duration / sim.timestep
    if LIMITS["steps"].exceeded(steps):
        raise conv.fail(length, LIMITS["steps"].refusal(
            f"{sim.duration:g} s at timestep {sim.timestep:g} s is {steps:.3g} physics steps"))
    nb, tr = len(s.controller.rbf_neighbor_levels), len(s.controller.rbf_tracking_levels)
    centres = nb * nb * tr * tr
    if LIMITS["rbf_centres"].exceeded(centres):
        key = "rbf_neighbor_levels" if nb >= tr else "rbf_tracking_levels"
        raise conv.fail(("controller", key), LIMITS["rbf_centres"].refusal(
            f"{nb} neighbour and {tr} tracking levels make {nb}^2 x {tr}^2 = {centres} RBF centres"))
    if LIMITS["walls"].exceeded(len(s.walls)):
        raise conv.fail(("walls",), LIMITS["walls"].refusal(f"{len(s.walls)} walls"))
    parts = estimate_memory(s)
    total = sum(parts.values())
    if LIMITS["memory_mb"].exceeded(total / 1e6):
        blame = {"recorded samples": length,
                 "RBF network": ("controller", "rbf_tracking_levels"),
                 "model": ("robots", "count"),
                 "neighbour pairs": ("controller", "detection_range"),
                 "compiled kernels": ("robots", "count")}
        biggest = max(parts, key=lambda k: parts[k])
        detail = ", ".join(f"{name} {size / 1e6:.0f} MB" for name, size in parts.items())
        raise conv.fail(blame[biggest], LIMITS["memory_mb"].refusal(
            f"the run needs about {total / 1e6:.0f} MB ({detail}; {s.robots.count} robots)"))


@functools.lru_cache(maxsize=1)
def kernels_load() -> float:
    """Bytes that loading swarm_mj's cached numba kernels adds to a process, by numba's version.

    Measured as the peak growth of a 2-robot, 0.05 s run (``tests/test_hostile.py``'s method):
    39-51 MB with numba 0.68.1, 25 MB with 0.60.0 (the lowest release pyproject allows). Read from
    the installed package's metadata: the configuration does not import numba.
    """
    from importlib.metadata import PackageNotFoundError, version

    try:
        major_minor = tuple(int(x) for x in version("numba").split(".")[:2])
    except (PackageNotFoundError, ValueError):
        return 52e6
    return 28e6 if major_minor <= (0, 60) else 52e6


def estimate_memory(s: Scenario) -> dict[str, float]:
    """Bytes a run of the scenario needs at its peak, by part: an upper bound within about 2x of
    what runs measured (tests/test_hostile.py checks both sides; the README has the figures).

    - Recorded samples: every kept sample (every control step, or every ``sample_period``) keeps
      positions, velocities, ranges and two flags of every robot (42 bytes, written once into the
      run's arrays) and about 26 metrics: 50 bytes per robot and 5 kB per sample.
    - RBF network: weights (N, n, 2) and features (N, n) with their temporaries: 48 bytes per robot
      and centre.
    - Model: MuJoCo's model and data, about 20 kB per robot.
    - Neighbour pairs: at most every robot within reach of another, at the densest packing of
      discs of the robots' radius (2 sqrt(3) r^2 per robot); about 100 bytes per pair.
    - Compiled kernels: loading numba's cached machine code adds to a process once, whatever the
      scenario (the plant's, the metrics' and the control step's kernels): :func:`kernels_load`.
    """
    n = s.robots.count
    sim, c = s.simulation, s.controller
    kept = sim.duration / sim.kept_period
    samples = math.floor(kept + 1e-9) + 1 + (abs(kept - round(kept)) > 1e-6)  # and the last step's
    groups = max(1, len(s.groups))
    centres = len(c.rbf_neighbor_levels) ** 2 * len(c.rbf_tracking_levels) ** 2
    reach = max(c.detection_range, c.obstacle_range,
                c.sensing_horizon if c.range_mode == "adaptive" else 0.0)
    per_robot = math.pi * reach**2 / (2.0 * math.sqrt(3.0) * s.robots.radius**2)
    pairs = n * min(n, per_robot)
    return {
        "recorded samples": samples * (50.0 * n + 400.0 * groups + 5000.0),
        "RBF network": 48.0 * n * centres + 200.0 * centres,
        "model": 20e3 * (n + len(s.walls) + pillar_count(s)),
        "neighbour pairs": 100.0 * pairs,
        "compiled kernels": kernels_load(),
    }



def pillar_count(s: Scenario) -> int:
    """Pillars of the scenario, counted without expanding its fields."""
    return sum(e.field.rows * e.field.cols if e.field is not None else 1 for e in s.obstacles)

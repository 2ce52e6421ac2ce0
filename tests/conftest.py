from __future__ import annotations

import textwrap

import pytest

from swarm_mj import parse_scenario


@pytest.fixture(scope="session", autouse=True)
def compiled_kernels_cached():
    """Compile (or load) the numba kernels once, first: the tests that start runs in subprocesses
    (signals, memory) then find numba's cache warm instead of compiling for seconds inside them."""
    import numpy as np

    from swarm_mj.geometry import regions
    from swarm_mj.law import paper as ctl
    from swarm_mj.law import paper_compiled as compiled

    params = ctl.ControllerParams()
    p = np.array([[0.0, 0.0], [1.0, 0.0]])
    obs = ctl.Observation(p, np.zeros_like(p), np.zeros(2), np.zeros(2), regions.circle(3.0),
                          np.ones(2, bool))
    compiled.step(params, ctl.initial_state(params, 2), obs, 0.01, in_place=True)

# A tiny scenario for fast tests: few robots, gentle speeds, no walls.
SMALL = """
robots: {count: 6, radius: 0.2, mass: 1.5, force_limit: 30.0}
initial: {center: [0.0, 0.0], size: [12.0, 12.0], speed_max: 1.0, min_separation: 2.0}
reference: {position: [0.0, 0.0], velocity: [1.0, 0.0]}
regions:
  - {start: 0.0, shape: circle, radius: 3.0}
simulation: {timestep: 0.002, control_period: 0.01, duration: 1.0, dynamics: ideal}
"""


# Two robots driven head-on by the shape term alone (no APF, no consensus, no network, no plant
# forces): with bodies they must collide, as points they pass through each other.
HEAD_ON = """
robots: {count: 2, radius: 0.3, mass: 1.0, force_limit: 5.0}
initial: {center: [0.0, 0.0], size: [4.0, 0.5], speed_max: 0.0, min_separation: 0.0}
reference: {velocity: [0.0, 0.0]}
regions: [{start: 0.0, shape: circle, radius: 0.5}]
controller: {k_q: 0.0, k_v: 0.0, network: false, shape_mode: force, shape_accel_max: 5.0}
plant: {dynamics: {model: none}, disturbance: {model: none}}
simulation: {duration: 3.0}
"""


@pytest.fixture
def head_on_text() -> str:
    return HEAD_ON


@pytest.fixture
def small_text() -> str:
    return textwrap.dedent(SMALL)


@pytest.fixture
def small(small_text: str):
    return parse_scenario(small_text, "small.yaml")

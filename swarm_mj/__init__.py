"""swarm_mj: region-based shape control of a robot swarm (Lan et al., 2018) simulated in MuJoCo.

The public API is small: load a scenario, run it, read the result.

    >>> from swarm_mj import load_scenario, run_scenario
    >>> result = run_scenario(load_scenario("scenarios/smoke.yaml"), dynamics="ideal")
    >>> result.passed
    >>> from swarm_mj import load_sweep
    >>> rows = load_sweep("results.csv")  # a sweep's table: one dict per run (load_sweep_frame: pandas)
"""

from __future__ import annotations

__version__ = "0.1.0"

from swarm_mj.config import Scenario, ScenarioError, load_scenario, parse_scenario
from swarm_mj.sim import RunResult, Simulation, run_scenario
from swarm_mj.sweep import load_sweep, load_sweep_frame

__all__ = [
    "RunResult",
    "Scenario",
    "ScenarioError",
    "Simulation",
    "__version__",
    "load_scenario",
    "load_sweep",
    "load_sweep_frame",
    "parse_scenario",
    "run_scenario",
]

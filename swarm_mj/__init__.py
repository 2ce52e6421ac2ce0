"""swarm_mj: region-based shape control of a robot swarm (Lan et al., 2018) simulated in MuJoCo.

The public API is small: load a scenario, run it, read the result.

    >>> from swarm_mj import load_scenario, run_scenario
    >>> result = run_scenario(load_scenario("scenarios/smoke.yaml"), dynamics="ideal")
    >>> result.passed
    >>> from swarm_mj import load_sweep
    >>> rows = load_sweep("results.csv")  # a sweep's table: one dict per run (load_sweep_frame: pandas)

A controller of your own implements the interface of :mod:`swarm_mj.law.api` (``Sensed``,
``RobotInfo``, ``reset``/``step``); the paper's law comes in named variants (``PRESETS``).

The names load on first use (PEP 562): ``import swarm_mj.law.paper`` or ``swarm_mj.scenario`` does
not load MuJoCo or rerun, which only the run loop and the outputs need.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from swarm_mj._version import __version__

if TYPE_CHECKING:
    from swarm_mj.law.api import ControllerError, RobotInfo, Sensed
    from swarm_mj.law.params import ControllerParams
    from swarm_mj.law.presets import PRESETS
    from swarm_mj.run.loop import RunResult, Simulation, run_scenario
    from swarm_mj.scenario.load import load_scenario, parse_scenario
    from swarm_mj.scenario.schema import Scenario, ScenarioError
    from swarm_mj.studies.sweep import load_sweep, load_sweep_frame

_HOMES = {
    "ControllerError": "swarm_mj.law.api",
    "RobotInfo": "swarm_mj.law.api",
    "Sensed": "swarm_mj.law.api",
    "ControllerParams": "swarm_mj.law.params",
    "PRESETS": "swarm_mj.law.presets",
    "RunResult": "swarm_mj.run.loop",
    "Simulation": "swarm_mj.run.loop",
    "run_scenario": "swarm_mj.run.loop",
    "load_scenario": "swarm_mj.scenario.load",
    "parse_scenario": "swarm_mj.scenario.load",
    "Scenario": "swarm_mj.scenario.schema",
    "ScenarioError": "swarm_mj.scenario.schema",
    "load_sweep": "swarm_mj.studies.sweep",
    "load_sweep_frame": "swarm_mj.studies.sweep",
}

__all__ = [  # what _HOMES names, and the version
    "PRESETS",
    "ControllerError",
    "ControllerParams",
    "RobotInfo",
    "RunResult",
    "Scenario",
    "ScenarioError",
    "Sensed",
    "Simulation",
    "__version__",
    "load_scenario",
    "load_sweep",
    "load_sweep_frame",
    "parse_scenario",
    "run_scenario",
]


def __getattr__(name: str) -> Any:
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module 'swarm_mj' has no attribute {name!r}")
    value = getattr(importlib.import_module(home), name)
    globals()[name] = value  # once: later lookups are plain attribute reads
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_HOMES})

"""The shipped scenarios: the ``scenarios/`` folder is the registry, a scenario's name its file stem.
"""

from __future__ import annotations

from pathlib import Path

from swarm_mj.scenario.schema import ScenarioError

# The shipped scenarios are package data: swarm_mj/scenarios is a link to the repository's top-level
# scenarios/ folder, which the wheel build follows and copies (pyproject package-data).
SCENARIO_DIR = Path(__file__).resolve().parent.parent / "scenarios"


def scenario_path(name_or_path: str) -> Path:
    """A path as given, or the shipped scenario of that name (``narrow_space``, ``speeds/x7``)."""
    p = Path(name_or_path)
    candidate = SCENARIO_DIR / f"{name_or_path}.yaml"
    if p.suffix in (".yaml", ".yml") or p.exists():
        return p
    if candidate.exists():  # a shipped name, or one in a folder of them: speeds/x7
        return candidate
    if "/" in name_or_path:
        return p
    names = sorted(x.stem for x in SCENARIO_DIR.glob("*.yaml"))
    raise ScenarioError(
        f"{name_or_path}: no such scenario file or shipped scenario; shipped: {', '.join(names)}"
    )

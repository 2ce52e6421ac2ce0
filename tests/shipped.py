"""The shipped scenario files as test parameters; the large swarms' marked slow.

Building a 10,000-robot model takes 15-17 s of CPU (MjSpec is quadratic in bodies), so the tests
that build or load every shipped model run the large ones with the slow tests (CI runs them too).
The MJCF of a large one (5 MB at 10,000 robots) is not kept in models/: ``swarm-mj model`` writes
it on demand (``model_file``).
"""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = sorted((ROOT / "scenarios").glob("*.yaml"))
LARGE = 1000  # robots: from here a shipped scenario's model tests are slow


def robot_count(path: Path) -> int:
    return int((yaml.safe_load(path.read_text()).get("robots") or {}).get("count", 0))


def is_large(path: Path) -> bool:
    return robot_count(path) >= LARGE


def shipped_params() -> list:
    """Every shipped file as a pytest parameter named by its stem; those of LARGE robots or more
    marked slow."""
    return [pytest.param(p, id=p.stem, marks=[pytest.mark.slow] if is_large(p) else [])
            for p in SHIPPED]

"""Raw arrays of a run in one ``.npz`` file, to redraw figures or analyse a run without rerunning it.

The file holds every per-sample array of :class:`swarm_mj.run.loop.RunResult` under the same name, each
metric as ``metric_<name>``, the geometry a figure needs (``walls`` as rows of centre and full size,
``robot_radius``), the scenario's ``figure_times`` (s; empty when it has none) and ``summary``, the
JSON text of :meth:`RunResult.summary`. It is plain numpy (no pickles), so ``numpy.load(path)``
reads it anywhere.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from swarm_mj.files.atomic import atomic_path
from swarm_mj.types import FloatArray

if TYPE_CHECKING:
    from swarm_mj.run.loop import RunResult

FORMAT_VERSION = 1
_ARRAYS = ("times", "positions", "velocities", "ref_positions", "region", "active")
_METRIC_PREFIX = "metric_"


@dataclass(frozen=True)
class SavedWall:
    """A wall as saved: centre and full side lengths, m."""

    center: tuple[float, float]
    size: tuple[float, float]


@dataclass(frozen=True)
class SavedRobots:
    """The robot parameters a figure needs."""

    count: int
    radius: float


@dataclass(frozen=True)
class SavedScenario:
    """The part of :class:`swarm_mj.scenario.schema.Scenario` kept in a saved run (attribute names match)."""

    name: str
    seed: int
    robots: SavedRobots
    walls: tuple[SavedWall, ...]
    source: str = ""
    figure_times: tuple[float, ...] = ()  # s; files saved before it was kept have none


@dataclass
class SavedRun:
    """A run read back by :func:`load_run`; attributes are named as in :class:`RunResult`.

    Attributes:
        scenario: Name, seed, robots and walls of the scenario.
        times: (T,), s.
        positions: (T, N, 2), m.
        velocities: (T, N, 2), m/s.
        ref_positions: (T, 2), m.
        region: (T, 5): a, b, a_in, b_in (m) and angle (rad), relative to p_r.
        active: (T, N).
        metrics: Metric name -> (T,).
        status: ``completed``, ``diverged`` or ``interrupted``.
        message: Why the run stopped early, or "".
        summary_data: The run's :meth:`RunResult.summary` as saved.
    """

    scenario: SavedScenario
    times: FloatArray
    positions: FloatArray
    velocities: FloatArray
    ref_positions: FloatArray
    region: FloatArray
    active: NDArray[np.bool_]
    metrics: dict[str, FloatArray]
    status: str = "completed"
    message: str = ""
    summary_data: dict[str, Any] = field(default_factory=dict)

    def summary(self) -> dict[str, Any]:
        """The summary saved with the run."""
        return dict(self.summary_data)


def save_run(result: RunResult, path: str | Path) -> Path:
    """Write the run's arrays to ``path`` (an ``.npz``), atomically: a temporary file, then a rename.

    Returns:
        The path written (exactly ``path``; numpy's habit of appending ``.npz`` is avoided).
    """
    path = Path(path)
    sc = result.scenario
    walls = np.array([[*w.center, *w.size] for w in sc.walls], dtype=np.float64).reshape(-1, 4)
    arrays: dict[str, Any] = {name: np.asarray(getattr(result, name)) for name in _ARRAYS}
    arrays.update({f"{_METRIC_PREFIX}{k}": np.asarray(v) for k, v in result.metrics.items()})
    arrays.update(
        format_version=np.int64(FORMAT_VERSION),
        walls=walls,
        robot_radius=np.float64(sc.robots.radius),
        figure_times=np.asarray(sc.figure_times, dtype=np.float64),
        scenario_name=np.str_(sc.name),
        seed=np.int64(sc.seed),
        status=np.str_(result.status),
        message=np.str_(result.message),
        summary=np.str_(json.dumps(result.summary())),
    )
    with atomic_path(path) as tmp, open(tmp, "xb") as fh:
        np.savez(fh, **arrays)
    return path


def load_run(path: str | Path) -> SavedRun:
    """Read a file written by :func:`save_run`.

    Raises:
        ValueError: The file is not a saved run of a known format version.
    """
    with np.load(Path(path), allow_pickle=False) as z:
        if "format_version" not in z.files:
            raise ValueError(f"{path}: not a swarm_mj run file (no format_version)")
        version = int(z["format_version"])
        if version != FORMAT_VERSION:
            raise ValueError(f"{path}: run file format {version}, this swarm_mj reads {FORMAT_VERSION}")
        arrays = {name: z[name] for name in _ARRAYS}
        metrics = {k[len(_METRIC_PREFIX):]: z[k] for k in z.files if k.startswith(_METRIC_PREFIX)}
        summary = json.loads(str(z["summary"]))
        walls = tuple(SavedWall((float(w[0]), float(w[1])), (float(w[2]), float(w[3]))) for w in z["walls"])
        scenario = SavedScenario(
            name=str(z["scenario_name"]),
            seed=int(z["seed"]),
            robots=SavedRobots(count=int(arrays["positions"].shape[1]), radius=float(z["robot_radius"])),
            walls=walls,
            source=str(summary.get("scenario_text", "")),
            figure_times=tuple(float(t) for t in z["figure_times"]) if "figure_times" in z.files else (),
        )
        return SavedRun(scenario=scenario, metrics=metrics, status=str(z["status"]),
                        message=str(z["message"]), summary_data=summary, **arrays)

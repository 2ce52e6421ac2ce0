"""``swarm-mj sweep``: the Cartesian product of parameter values, seeds and dynamics.

One row per run: the parameters, seed, dynamics, status, pass/fail of the scenario's expectations,
wall time, an error column (a failed run is recorded, never fatal to the sweep) and every final
metric. Runs go to worker processes (``concurrent.futures``) or, with ``--ray``, to Ray tasks
on a cluster. Rows are appended to the CSV as they finish, so Ctrl-C loses no finished row, and a
rerun of the same command skips the rows already there.
"""

from __future__ import annotations

import csv
import itertools
import math
import os
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from swarm_mj.arrays import temporary_sibling
from swarm_mj.config import ScenarioError, parse_scenario
from swarm_mj.expectations import METRICS

KEY_COLUMNS = ("seed", "dynamics")
RESULT_COLUMNS = ("status", "passed", "error", "wall_time")


@dataclass(frozen=True)
class Job:
    """One run of the sweep: scenario text, overrides (dotted key -> YAML value), seed, dynamics."""

    text: str
    file: str
    overrides: tuple[tuple[str, str], ...]
    seed: int
    dynamics: str

    def key(self) -> tuple[str, ...]:
        return (*(value for _, value in self.overrides), str(self.seed), self.dynamics)


def split_values(text: str) -> list[str]:
    """``1.0,1.3,[0.004,1.0]`` -> ['1.0', '1.3', '[0.004,1.0]']: commas inside brackets stay."""
    values, depth, current = [], 0, ""
    for ch in text:
        depth += ch in "[{"
        depth -= ch in "]}"
        if ch == "," and depth == 0:
            values.append(current.strip())
            current = ""
        else:
            current += ch
    values.append(current.strip())
    return [v for v in values if v]


def parse_grid(pairs: Sequence[str]) -> dict[str, list[str]]:
    """``["controller.k_v=1.0,1.3", ...]`` -> {"controller.k_v": ["1.0", "1.3"], ...}."""
    grid: dict[str, list[str]] = {}
    for pair in pairs:
        key, sep, values = pair.partition("=")
        if not sep or not key.strip() or not split_values(values):
            raise ScenarioError(f"--set {pair}: write KEY=V1,V2,..., e.g. controller.k_v=1.0,1.3")
        grid[key.strip()] = split_values(values)
    return grid


def jobs(text: str, file: str, grid: dict[str, list[str]], seeds: Sequence[int],
         dynamics: Sequence[str]) -> list[Job]:
    """Every combination, each validated up front so that a bad value fails before any run."""
    keys = list(grid)
    out = []
    for values in itertools.product(*(grid[k] for k in keys)):
        overrides = tuple(zip(keys, values, strict=True))
        parse_scenario(text, file, dict(overrides))  # raises ScenarioError naming key and value
        out.extend(Job(text, file, overrides, seed, dyn) for seed in seeds for dyn in dynamics)
    return out


def run_job(job: Job) -> dict[str, Any]:
    """Run one job and return its row; any failure becomes the row's error, never an exception."""
    from swarm_mj.sim import run_scenario

    row: dict[str, Any] = {**dict(job.overrides), "seed": job.seed, "dynamics": job.dynamics}
    started = time.perf_counter()
    try:
        scenario = parse_scenario(job.text, job.file, dict(job.overrides))
        result = run_scenario(scenario, dynamics=job.dynamics, seed=job.seed)  # type: ignore[arg-type]
        summary = result.summary()
        row.update(status=result.status, passed=result.passed, error=result.message)
        row.update({f"check: {c['check']}": c["passed"] for c in summary["checks"]})
        row.update({f"worst: {c['check']}": c["observed"] for c in summary["checks"]})
        row.update(summary["final_metrics"])
    except Exception as err:  # noqa: BLE001 - a sweep records every failure and goes on
        row.update(status="error", passed=False, error=f"{type(err).__name__}: {err}")
    row["wall_time"] = round(time.perf_counter() - started, 3)
    return row


def columns(grid_keys: Sequence[str], expect: Sequence[str]) -> list[str]:
    return [*grid_keys, *KEY_COLUMNS, *RESULT_COLUMNS, *(f"check: {e.strip()}" for e in expect),
            *(f"worst: {e.strip()}" for e in expect), *METRICS]


def _done_keys(path: Path, header: list[str], n_keys: int) -> set[tuple[str, ...]]:
    """Keys of the complete rows already in ``path``.

    An interrupted run (its worker was signalled) is not done: its row is dropped from the file
    (rewritten atomically) so that the resumed sweep's row replaces it.
    """
    if not path.exists() or path.stat().st_size == 0:
        return set()
    with open(path, newline="") as fh:
        reader = csv.reader(fh)
        existing = next(reader, None)
        if existing != header:
            raise ScenarioError(f"{path}: holds another sweep (its columns differ); use another --out")
        rows = [row for row in reader if len(row) == len(header)]
    status = header.index("status")
    kept = [row for row in rows if row[status] != "interrupted"]
    if len(kept) < len(rows):
        tmp = temporary_sibling(path)
        with open(tmp, "w", newline="") as fh:
            csv.writer(fh).writerows([header, *kept])
        os.replace(tmp, path)
    return {tuple(row[:n_keys]) for row in kept}


def _cell(value: Any) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return ""
    return str(value)


class _Local:
    """Worker processes on this machine."""

    def __init__(self, workers: int) -> None:
        self.pool = ProcessPoolExecutor(max_workers=workers)

    def map_unordered(self, todo: list[Job]) -> Iterator[dict[str, Any]]:
        pending: set[Future[dict[str, Any]]] = {self.pool.submit(run_job, job) for job in todo}
        while pending:
            finished, pending = wait(pending, return_when=FIRST_COMPLETED)
            for future in finished:
                yield future.result()

    def close(self, interrupted: bool = False) -> None:
        processes = list((getattr(self.pool, "_processes", None) or {}).values())
        self.pool.shutdown(wait=False, cancel_futures=True)
        if interrupted:
            # Jobs already handed to a worker are not cancelled by shutdown, and the interpreter
            # would wait for them at exit; the rows finished so far are on disk, so stop now. SIGKILL:
            # a forked worker keeps the CLI's SIGTERM handler, which only interrupts its current run.
            for process in processes:
                process.kill()


class _Ray:
    """Ray tasks, on the cluster at ``address`` or on a local Ray instance ("local")."""

    def __init__(self, address: str) -> None:
        try:
            import ray
        except ImportError as exc:
            raise ScenarioError("--ray needs Ray: pip install 'swarm_mj[ray]'") from exc
        self.ray = ray
        if not ray.is_initialized():
            ray.init(address=None if address == "local" else address, include_dashboard=False,
                     log_to_driver=False, runtime_env={"py_modules": [str(Path(__file__).parent)]})
        self.remote = ray.remote(run_job)

    def map_unordered(self, todo: list[Job]) -> Iterator[dict[str, Any]]:
        pending = [self.remote.remote(job) for job in todo]
        while pending:
            finished, pending = self.ray.wait(pending, num_returns=1)
            yield self.ray.get(finished[0])

    def close(self, interrupted: bool = False) -> None:
        pass  # the caller's Ray session (or the cluster) stays up


def sweep(text: str, file: str, grid: dict[str, list[str]], seeds: Sequence[int], dynamics: Sequence[str],
          out: Path, workers: int = 1, ray_address: str | None = None,
          progress: Callable[[str], None] | None = None) -> tuple[int, int, int]:
    """Run what is not yet in ``out``; returns (runs done now, failures, rows skipped)."""
    scenario = parse_scenario(text, file)
    todo = jobs(text, file, grid, seeds, dynamics)
    header = columns(list(grid), scenario.expect)
    n_keys = len(grid) + len(KEY_COLUMNS)
    done = _done_keys(out, header, n_keys)
    skipped = sum(job.key() in done for job in todo)
    todo = [job for job in todo if job.key() not in done]
    out.parent.mkdir(parents=True, exist_ok=True)
    new_file = not out.exists() or out.stat().st_size == 0
    backend: _Local | _Ray = _Ray(ray_address) if ray_address else _Local(workers)
    finished = failures = 0
    started = time.perf_counter()
    interrupted = True  # until the loop ends normally
    try:
        with open(out, "a", newline="") as fh:
            writer = csv.writer(fh)
            if new_file:
                writer.writerow(header)
            for row in backend.map_unordered(todo):
                writer.writerow([_cell(row.get(c)) for c in header])
                fh.flush()
                os.fsync(fh.fileno())
                finished += 1
                failures += not row.get("passed", False)
                if progress:
                    rate = (time.perf_counter() - started) / finished
                    progress(f"{finished}/{len(todo)} runs ({skipped} already done), {failures} failed "
                             f"or not passed, about {rate * (len(todo) - finished):.0f} s left")
        interrupted = False
    finally:
        backend.close(interrupted)
    return finished, failures, skipped


def summarize(path: Path, metric: str | None = None, parameter: str | None = None,
              plot: Path | None = None) -> str:
    """Pass rate and mean ± spread of a metric per value of each parameter (and an optional plot)."""
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    if not rows:
        raise ScenarioError(f"{path}: no rows")
    header = list(rows[0])
    params = header[: header.index("seed")]
    metric = metric or "inside_fraction"
    if metric not in header:
        raise ScenarioError(f"--metric {metric}: not a column of {path}")
    lines = [f"{len(rows)} runs; pass rate {sum(r['passed'] == 'True' for r in rows) / len(rows):.0%}"]
    for p in [*params, "dynamics"]:
        lines.append(f"{p}:")
        for value in sorted({r[p] for r in rows}):
            group = [r for r in rows if r[p] == value]
            xs = [float(r[metric]) for r in group if r[metric] not in ("", None)]
            mean = sum(xs) / len(xs) if xs else float("nan")
            std = math.sqrt(sum((x - mean) ** 2 for x in xs) / len(xs)) if xs else float("nan")
            passed = sum(r["passed"] == "True" for r in group) / len(group)
            lines.append(f"  {value:<16} runs {len(group):4d}  pass {passed:6.1%}  "
                         f"{metric} {mean:.4g} ± {std:.2g}")
    if plot:
        _plot(rows, metric, parameter or (params[0] if params else "seed"), plot)
        lines.append(f"wrote {plot}")
    return "\n".join(lines)


def _plot(rows: list[dict[str, str]], metric: str, parameter: str, path: Path) -> None:
    try:
        import matplotlib
    except ImportError as exc:
        raise ScenarioError("the plot needs matplotlib: pip install 'swarm_mj[plot]'") from exc
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    for dyn in sorted({r["dynamics"] for r in rows}):
        pts = [(r[parameter], float(r[metric])) for r in rows if r["dynamics"] == dyn and r[metric]]
        labels = sorted({x for x, _ in pts}, key=lambda v: float(v) if _is_number(v) else v)
        ax.plot([labels.index(x) for x, _ in pts], [y for _, y in pts], "o", alpha=0.5, label=dyn)
        ax.set_xticks(range(len(labels)), labels)
    ax.set_xlabel(parameter)
    ax.set_ylabel(metric)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


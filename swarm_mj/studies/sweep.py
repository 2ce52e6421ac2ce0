"""``swarm-mj sweep``: the Cartesian product of parameter values, seeds and dynamics.

One row per run, in snake_case columns: ``scenario``, the parameters (``controller.k_v`` ->
``controller_k_v``), ``seed``, ``dynamics``, ``status``, ``passed``, ``error`` (a failed run is
recorded, never fatal to the sweep), ``wall_time``, ``check_<expectation>`` (True, False, or n/a
for a check that cannot apply in the row's dynamics) and ``worst_<expectation>`` (the worst
observed value) for each of the scenario's expectations, and every final metric. Runs go to
worker processes (``concurrent.futures``, which exit when the sweep's process dies) or, with
``--ray``, to Ray tasks on a cluster.

Rows are appended whole as they finish, so Ctrl-C or a kill loses no finished row, and a rerun of the
same command skips the rows already there. Reading the file back is strict: a last line cut short is
dropped and run again, a line that is not a row of the sweep is refused, never counted. When the
sweep ends the file is sorted by parameters, seed and dynamics. :func:`load_sweep` gives the table as
records, :func:`load_sweep_frame` as a pandas DataFrame.
"""

from __future__ import annotations

import contextlib
import csv
import ctypes
import io
import itertools
import math
import os
import re
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from swarm_mj.files.atomic import atomic_path, reason, write_text
from swarm_mj.scenario.expectations import METRICS
from swarm_mj.scenario.load import parse_scenario
from swarm_mj.scenario.schema import ScenarioError
from swarm_mj.types import RUN_STATUSES, STEPS

PR_SET_PDEATHSIG = 1  # linux/prctl.h: the signal a process gets when its parent dies
PARENT_POLL = 0.5  # s between a worker's checks that its parent is alive

SCENARIO_COLUMN = "scenario"
KEY_COLUMNS = ("seed", "dynamics", "step")
RESULT_COLUMNS = ("status", "passed", "error", "wall_time")
STATUSES = (*RUN_STATUSES, "error")  # a run that raised is an error row
DYNAMICS = ("contact", "ideal")
CHECK_PREFIX, WORST_PREFIX = "check_", "worst_"
_OPERATORS = ((">=", " ge "), ("<=", " le "), ("==", " eq "), ("!=", " ne "), (">", " gt "), ("<", " lt "))


def column_name(text: str) -> str:
    """A snake_case column name: ``controller.k_v`` -> ``controller_k_v``, ``inside_fraction >= 0.95
    at t=6`` -> ``inside_fraction_ge_0_95_at_t_6`` (operators as words, a minus sign as ``neg``)."""
    for op, word in _OPERATORS:
        text = text.replace(op, word)
    text = re.sub(r"-(?=[0-9.])", " neg ", text)
    return re.sub(r"[^0-9a-zA-Z]+", "_", text).strip("_").lower() or "value"


@dataclass(frozen=True)
class Job:
    """One run of the sweep: scenario text, overrides (dotted key -> YAML value), seed, dynamics and
    the control step (``compiled``, ``numpy`` or ``deferred``: a column, so that a row says which
    step made it and a resumed sweep with another step runs its own rows)."""

    text: str
    file: str
    overrides: tuple[tuple[str, str], ...]
    seed: int
    dynamics: str
    step: str = "compiled"

    def key(self) -> tuple[str, ...]:
        return (*(value for _, value in self.overrides), str(self.seed), self.dynamics, self.step)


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
         dynamics: Sequence[str], step: str = "compiled") -> list[Job]:
    """Every combination, each validated up front so that a bad value fails before any run."""
    keys = list(grid)
    out: list[Job] = []
    for values in itertools.product(*(grid[k] for k in keys)):
        overrides = tuple(zip(keys, values, strict=True))
        parse_scenario(text, file, dict(overrides))  # raises ScenarioError naming key and value
        out.extend(Job(text, file, overrides, seed, dyn, step) for seed in seeds for dyn in dynamics)
    return out


def run_job(job: Job) -> dict[str, Any]:
    """Run one job and return its row; any failure becomes the row's error, never an exception."""
    from swarm_mj.run.loop import run_scenario

    row: dict[str, Any] = {column_name(k): v for k, v in job.overrides}
    row.update(seed=job.seed, dynamics=job.dynamics, step=job.step)
    started = time.perf_counter()
    try:
        scenario = parse_scenario(job.text, job.file, dict(job.overrides))
        row[SCENARIO_COLUMN] = scenario.name
        result = run_scenario(scenario, dynamics=job.dynamics, seed=job.seed,  # type: ignore[arg-type]
                              step=job.step)  # type: ignore[arg-type]
        summary = result.summary()
        row.update(status=result.status, passed=result.passed, error=result.message)
        row.update({CHECK_PREFIX + column_name(c["check"]): c["passed"] for c in summary["checks"]})
        row.update({WORST_PREFIX + column_name(c["check"]): c["observed"] for c in summary["checks"]})
        row.update(summary["final_metrics"])
    except Exception as err:  # noqa: BLE001 - a sweep records every failure and goes on
        row.update(status="error", passed=False, error=f"{type(err).__name__}: {err}")
    row["wall_time"] = round(time.perf_counter() - started, 3)
    return row


def columns(grid_keys: Sequence[str], expect: Sequence[str]) -> list[str]:
    """The CSV's header: scenario, parameters, seed, dynamics, step, results, checks, worst values,
    metrics."""
    checks = [column_name(e) for e in expect]
    names = [SCENARIO_COLUMN, *(column_name(k) for k in grid_keys), *KEY_COLUMNS, *RESULT_COLUMNS,
             *(CHECK_PREFIX + c for c in checks), *(WORST_PREFIX + c for c in checks), *METRICS]
    return list(dict.fromkeys(names))  # one expectation written twice is one column


def _parameters(header: Sequence[str]) -> list[str]:
    return list(header[1 : header.index("seed")])


def _check_header(path: Path, header: list[str]) -> None:
    """Refuse a CSV that swarm_mj's sweep did not write."""
    fixed = [SCENARIO_COLUMN, *KEY_COLUMNS, *RESULT_COLUMNS]
    if header[:1] != [SCENARIO_COLUMN] or any(c not in header for c in fixed):
        old = any(c.startswith("check: ") for c in header)
        raise ScenarioError(f"{path}: not a sweep CSV of this swarm_mj (its header lacks "
                            f"{', '.join(c for c in fixed if c not in header) or 'scenario first'})"
                            + ("; it was written before the columns were renamed: use another --out"
                               if old else ""))
    start = header.index("seed")
    if header[start : start + len(KEY_COLUMNS) + len(RESULT_COLUMNS)] != [*KEY_COLUMNS, *RESULT_COLUMNS]:
        raise ScenarioError(f"{path}: not a sweep CSV of this swarm_mj (columns out of order)")


def _is_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _row_problem(row: list[str], header: list[str]) -> str | None:
    """Why ``row`` is not a row of a sweep with ``header``, or None."""
    if len(row) != len(header):
        return f"{len(row)} fields where the header has {len(header)}"
    cell = dict(zip(header, row, strict=True))
    if not re.fullmatch(r"-?[0-9]+", cell["seed"]):
        return f"seed {cell['seed']!r} is not an integer"
    if cell["dynamics"] not in DYNAMICS:
        return f"dynamics {cell['dynamics']!r} is not contact or ideal"
    if cell["step"] not in STEPS:
        return f"step {cell['step']!r} is not one of {', '.join(STEPS)}"
    if cell["status"] not in STATUSES:
        return f"status {cell['status']!r} is not one of {', '.join(STATUSES)}"
    if cell["passed"] not in ("True", "False"):
        return f"passed {cell['passed']!r} is not True or False"
    if not _is_float(cell["wall_time"]):
        return f"wall_time {cell['wall_time']!r} is not a number"
    for name in header[header.index("wall_time") + 1 :]:
        value = cell[name]
        if name.startswith(CHECK_PREFIX):
            # n/a: a check that cannot apply in the row's dynamics (contacts in the ideal one)
            if value not in ("", "True", "False", "n/a"):
                return f"{name} {value!r} is not True, False, n/a or empty"
        elif value and not _is_float(value):
            return f"{name} {value!r} is not a number"
    return None


@dataclass
class SweepTable:
    """A sweep's CSV as read back: its header, its good rows and the damage found.

    Attributes:
        header: The column names.
        rows: The rows that are whole and well formed, in file order.
        cut: (line number, text) of a last line cut short by a killed or failed write, if any.
        bad: (line number, why) of each line that is not a row of this sweep.
    """

    header: list[str]
    rows: list[list[str]]
    cut: tuple[int, str] | None = None
    bad: list[tuple[int, str]] = field(default_factory=list)

    def key(self, row: list[str]) -> tuple[str, ...]:
        """The run a row holds: parameter values, seed, dynamics, step."""
        return (*row[1 : self.header.index("seed")], row[self.header.index("seed")],
                row[self.header.index("dynamics")], row[self.header.index("step")])


def read_table(path: Path) -> SweepTable | None:
    """Read a sweep's CSV strictly (None if it is missing or empty).

    Every record swarm_mj writes is one line ending in a newline, so a last line without one was
    cut short; it is reported in ``cut``, never read as a row. Any other line that is not a row of
    the sweep (wrong number of fields, a value of the wrong kind) is reported in ``bad``.

    Raises:
        ScenarioError: The file is not UTF-8 text or not a sweep CSV.
    """
    try:
        data = path.read_bytes()
    except OSError as err:
        raise ScenarioError(f"{path}: cannot read ({reason(err)})") from None
    try:
        text = data.decode()
    except UnicodeDecodeError as err:
        raise ScenarioError(f"{path}: not a sweep CSV (not UTF-8 text at byte {err.start})") from None
    lines = text.split("\n")
    tail = lines.pop()  # "" when the file ends in a newline
    if not lines:  # nothing but a header cut short
        return None if not tail else SweepTable(header=[], rows=[], cut=(1, tail))
    header = next(csv.reader([lines[0]]))
    _check_header(path, header)
    table = SweepTable(header=header, rows=[])
    if tail:
        table.cut = (len(lines) + 1, tail)
    for number, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue  # a blank line holds nothing; a rewrite drops it
        try:
            row = next(csv.reader([line]))
        except csv.Error as err:
            table.bad.append((number, f"not CSV ({err})"))
            continue
        problem = _row_problem(row, header)
        if problem:
            table.bad.append((number, problem))
        else:
            table.rows.append(row)
    return table


def _refuse_bad_lines(path: Path, table: SweepTable) -> None:
    if table.bad:
        (number, why), more = table.bad[0], len(table.bad) - 1
        raise ScenarioError(f"{path}: line {number} is not a row of this sweep ({why})"
                            + (f", nor {'is' if more == 1 else 'are'} {more} other line{'s' * (more > 1)}"
                               if more else "")
                            + "; remove them or use another --out")


def _number_first(text: str) -> tuple[int, float, str]:
    """Sort key of a cell: numbers in numeric order, then other text in text order."""
    return (0, float(text), "") if _is_float(text) else (1, 0.0, text)


def _sort_key(table: SweepTable) -> Callable[[list[str]], tuple[Any, ...]]:
    def key(row: list[str]) -> tuple[Any, ...]:
        *params, seed, dyn, step = table.key(row)
        return (*(_number_first(p) for p in params), int(seed), dyn, step)

    return key


def _rewrite(path: Path, header: list[str], rows: list[list[str]]) -> None:
    """Write the whole CSV again, atomically."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerows([header, *rows])
    write_text(path, buffer.getvalue())


def _tidy(table: SweepTable) -> list[list[str]]:
    """One row per run (the last written wins), sorted by parameters, seed and dynamics."""
    unique = {table.key(row): row for row in table.rows}
    return sorted(unique.values(), key=_sort_key(table))


def _done_keys(path: Path, header: list[str], report: Callable[[str], None] | None = None
               ) -> set[tuple[str, ...]]:
    """Keys of the complete rows already in ``path``, after repairing what can be repaired.

    A last line cut short (a write killed or failed half-way) and an interrupted run (its worker was
    signalled) are not done: they are dropped from the file (rewritten atomically) so that the
    resumed sweep's row replaces them. Lines that are not rows of this sweep are refused.
    """
    if not path.exists() or path.stat().st_size == 0:
        return set()
    table = read_table(path)
    if table is None:
        return set()
    if not table.header:  # only a cut header: start the file again
        if report:
            report(f"{path}: its header was cut short (a write that was killed or failed); the file is "
                   "started again")
        path.unlink()
        return set()
    if table.header != header:
        raise ScenarioError(f"{path}: holds another sweep (its columns differ); use another --out")
    _refuse_bad_lines(path, table)
    status = header.index("status")
    kept = [row for row in table.rows if row[status] != "interrupted"]
    if table.cut is not None or len(kept) < len(table.rows):
        if table.cut is not None and report:
            report(f"{path}: line {table.cut[0]} was cut short (a write that was killed or failed); "
                   "it is dropped and its run done again")
        _rewrite(path, header, kept)
    return {table.key(row) for row in kept}


def _cell(value: Any) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return ""
    return " ".join(str(value).splitlines())  # one record, one line: how a cut line is told


def _append(fd: int, line: bytes) -> None:
    """Append one whole line or nothing: a failed write (a full disk) is cut back off the file."""
    size = os.fstat(fd).st_size
    try:
        view = memoryview(line)
        while view:
            view = view[os.write(fd, view):]
        os.fsync(fd)
    except BaseException:
        with contextlib.suppress(OSError):
            os.ftruncate(fd, size)
        raise


def _watch_parent(parent: int) -> None:
    while True:
        time.sleep(PARENT_POLL)
        if os.getppid() != parent:
            os._exit(1)


def _worker_init(parent: int) -> None:
    """Make a worker process exit when the sweep's process dies, even by SIGKILL (which runs no
    cleanup): on Linux the kernel signals it (PR_SET_PDEATHSIG); everywhere a thread polls getppid."""
    if sys.platform.startswith("linux"):
        with contextlib.suppress(OSError, AttributeError):
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    if os.getppid() != parent:  # the parent died before the line above took effect
        os._exit(1)
    threading.Thread(target=_watch_parent, args=(parent,), name="swarm_mj-parent", daemon=True).start()


class _Local:
    """Worker processes on this machine."""

    def __init__(self, workers: int) -> None:
        self.pool = ProcessPoolExecutor(max_workers=workers, initializer=_worker_init,
                                        initargs=(os.getpid(),))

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
                     log_to_driver=False, runtime_env={"py_modules": [str(Path(__file__).parent.parent)]})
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
          progress: Callable[[str], None] | None = None,
          warn: Callable[[str], None] | None = None, step: str = "compiled") -> tuple[int, int, int]:
    """Run what is not yet in ``out``; returns (runs done now, failures, rows skipped).

    ``progress`` gets a line per finished run, ``warn`` (else ``progress``) a line about a repair of
    ``out`` (a last line cut short is dropped). ``step`` is the control step of every run.

    Each row is appended whole as its run ends (a failed write is cut back off the file), so a
    killed sweep loses only the runs in progress. When every run is done the file is rewritten,
    atomically, with one row per run in a stable order: by parameters, seed and dynamics.

    Raises:
        ScenarioError: ``out`` holds another sweep or lines that are not rows of this one.
        OSError: A row could not be written (the rows before it are kept).
    """
    scenario = parse_scenario(text, file)
    todo = jobs(text, file, grid, seeds, dynamics, step)
    header = columns(list(grid), scenario.expect)
    done = _done_keys(out, header, warn or progress)
    skipped = sum(job.key() in done for job in todo)
    todo = [job for job in todo if job.key() not in done]
    out.parent.mkdir(parents=True, exist_ok=True)
    backend: _Local | _Ray = _Ray(ray_address) if ray_address else _Local(workers)
    finished = failures = 0
    started = time.perf_counter()
    interrupted = True  # until the loop ends normally

    def line(values: Sequence[str]) -> bytes:
        buffer = io.StringIO()
        csv.writer(buffer, lineterminator="\n").writerow(values)
        return buffer.getvalue().encode()

    try:
        fd = os.open(out, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        try:
            if os.fstat(fd).st_size == 0:
                _append(fd, line(header))
            for row in backend.map_unordered(todo):
                row.setdefault(SCENARIO_COLUMN, scenario.name)
                _append(fd, line([_cell(row.get(c)) for c in header]))
                finished += 1
                failures += not row.get("passed", False)
                if progress:
                    rate = (time.perf_counter() - started) / finished
                    progress(f"{finished}/{len(todo)} runs ({skipped} already done), {failures} failed "
                             f"or not passed, about {rate * (len(todo) - finished):.0f} s left")
        finally:
            os.close(fd)
        interrupted = False
    finally:
        backend.close(interrupted)
    table = read_table(out)
    if table is not None:
        tidy = _tidy(table)
        if tidy != table.rows:
            _rewrite(out, header, tidy)
    return finished, failures, skipped


def _typed(name: str, text: str, parameters: set[str]) -> Any:
    """A cell as Python: numbers as int or float, True/False as bool, an empty cell as None (a
    check's ``n/a`` stays the string "n/a")."""
    if name in ("scenario", "dynamics", "step", "status", "error"):
        return text
    if text == "":
        return None
    if text in ("True", "False"):
        return text == "True"
    if name == "seed":
        return int(text)
    if _is_float(text):
        return int(text) if name in parameters and re.fullmatch(r"-?[0-9]+", text) else float(text)
    return text  # a parameter such as [0.004, 1.0]


def load_sweep(path: str | Path) -> list[dict[str, Any]]:
    """A sweep's CSV as a list of records (one dict per run, values typed), in the file's order.

    Raises:
        ScenarioError: The file is missing, not a sweep CSV, or holds lines that are not rows (a
            last line cut short is left out).
    """
    path = Path(path)
    if not path.is_file():
        raise ScenarioError(f"{path}: no such sweep CSV")
    table = read_table(path)
    if table is None or not table.header:
        return []
    _refuse_bad_lines(path, table)
    params = set(_parameters(table.header))
    return [{name: _typed(name, value, params) for name, value in zip(table.header, row, strict=True)}
            for row in table.rows]


def load_sweep_frame(path: str | Path) -> Any:
    """A sweep's CSV as a pandas DataFrame, one row per run (needs pandas).

    Raises:
        RuntimeError: pandas is not installed.
        ScenarioError: As :func:`load_sweep`.
    """
    try:
        import pandas as pd
    except ImportError as exc:
        raise RuntimeError("load_sweep_frame needs pandas: pip install pandas "
                           "(load_sweep gives the same table as a list of dicts)") from exc
    records = load_sweep(path)
    table = read_table(Path(path))
    return pd.DataFrame.from_records(records, columns=table.header if table else None)


def summarize(path: Path, metric: str | None = None, parameter: str | None = None,
              plot: Path | None = None) -> str:
    """Pass rate and mean ± spread of a metric per value of each parameter (and an optional plot)."""
    table = read_table(path)
    if table is None or not table.rows:
        raise ScenarioError(f"{path}: no rows")
    _refuse_bad_lines(path, table)
    header = table.header
    rows = [dict(zip(header, row, strict=True)) for row in table.rows]
    params = _parameters(header)
    metric = metric or "inside_fraction"
    if metric not in header:
        raise ScenarioError(f"--metric {metric}: not a column of {path}")
    lines = [f"{len(rows)} runs; pass rate {sum(r['passed'] == 'True' for r in rows) / len(rows):.0%}"]
    if table.cut is not None:
        lines.append(f"(line {table.cut[0]} was cut short and is not counted)")
    for p in [*params, "dynamics", "step"]:
        lines.append(f"{p}:")
        for value in sorted({r[p] for r in rows}, key=_number_first):
            group = [r for r in rows if r[p] == value]
            xs = [float(r[metric]) for r in group if r[metric] not in ("", None)]
            mean = sum(xs) / len(xs) if xs else float("nan")
            std = math.sqrt(sum((x - mean) ** 2 for x in xs) / len(xs)) if xs else float("nan")
            passed = sum(r["passed"] == "True" for r in group) / len(group)
            lines.append(f"  {value:<16} runs {len(group):4d}  pass {passed:6.1%}  "
                         f"{metric} {mean:.4g} ± {std:.2g}")
    if plot:
        axis = column_name(parameter) if parameter else (params[0] if params else "seed")
        if axis not in header:
            raise ScenarioError(f"--plot-param {parameter}: not a parameter of {path} "
                                f"(it has {', '.join(params) or 'none'})")
        _plot(rows, metric, axis, plot)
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
        labels = sorted({x for x, _ in pts}, key=lambda v: float(v) if _is_float(v) else v)
        ax.plot([labels.index(x) for x, _ in pts], [y for _, y in pts], "o", alpha=0.5, label=dyn)
        ax.set_xticks(range(len(labels)), labels)
    ax.set_xlabel(parameter)
    ax.set_ylabel(metric)
    ax.legend()
    fig.tight_layout()
    try:
        with atomic_path(path) as tmp, open(tmp, "xb") as fh:
            fig.savefig(fh, format="png", dpi=90)
    finally:
        plt.close(fig)


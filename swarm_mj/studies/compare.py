"""Contact-aware against idealised dynamics, or one control law against another.

Dynamics: the same scenario, seed, controller and disturbance.

For each seed the scenario runs twice from the same initial state, once with contacts (``contact``)
and once with contacts disabled (``ideal``: point robots, walls that act on nothing), and the
runs are summarised by the figures below. ``swarm-mj compare`` prints the table (mean ± spread over
seeds, and the difference contact - ideal) and writes it as CSV and JSON, together with one rerun
recording that holds both runs of the first seed side by side and a plot of the key metrics.

Controllers (:func:`compare_controllers`): the same scenario, seeds, plant and disturbance under each
law, in each dynamics; the same figures, one column per law, and the difference of the first two.
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from swarm_mj.files.atomic import OutputsNotWritten, atomic_path, reason, write_text
from swarm_mj.run.loop import RunResult, run_scenario
from swarm_mj.scenario.schema import Scenario
from swarm_mj.types import FloatArray, StepName
from swarm_mj.world.walls import inside_walls, wall_bounds

DYNAMICS = ("contact", "ideal")
FORMED = 0.95  # inside fraction that counts as "formed"
DIVERGENCE_MATTERS = 0.1  # m: mean |p_contact - p_ideal| from which the contact model matters


@dataclass(frozen=True)
class Figure:
    """One row of the comparison table: how a number is read off a run."""

    name: str
    unit: str
    read: Callable[[RunResult], float]


def _integral(result: RunResult, metric: str) -> float:
    """Time integral of a metric over the run (left Riemann sum on the sample grid)."""
    if len(result.times) < 2 or metric not in result.metrics:
        return float("nan")
    dt = np.diff(result.times)
    return float(np.sum(np.nan_to_num(result.metrics[metric][:-1]) * dt))


def _time_to_form(result: RunResult) -> float:
    """First time at which the inside fraction reaches FORMED, s (NaN if never)."""
    hit = np.flatnonzero(result.metrics["inside_fraction"] >= FORMED)
    return float(result.times[hit[0]]) if len(hit) else float("nan")


def _wall_crossers(result: RunResult) -> float:
    """Robots whose centre was inside a wall at some sample: a point robot that passed into it."""
    walls = result.scenario.walls
    if not walls or len(result.times) == 0:
        return 0.0
    inside = inside_walls(result.positions, *wall_bounds(walls))  # (T, N, W)
    return float(np.count_nonzero(np.any(inside, axis=(0, 2))))


def _mean(series: FloatArray) -> float:
    """Mean over the finite samples; NaN where there is none (a metric the law does not provide)."""
    finite = series[np.isfinite(series)]
    return float(np.mean(finite)) if len(finite) else float("nan")


def _check_times(scenario: Scenario) -> list[float]:
    from swarm_mj.scenario.expectations import parse_expectation

    times = [parse_expectation(e) for e in scenario.expect]
    return sorted({e.time for e in times if e.metric == "inside_fraction" and e.mode == "at" and e.time})


def _at(metric: str, t: float) -> Callable[[RunResult], float]:
    def read(result: RunResult) -> float:
        if len(result.times) == 0 or result.times[-1] < t - 1e-9:
            return float("nan")
        return float(result.metrics[metric][int(np.argmin(np.abs(result.times - t)))])

    return read


def figures(scenario: Scenario) -> list[Figure]:
    """The comparison's rows for a scenario (its inside-fraction check times become rows)."""
    rows = [Figure("time to form (inside >= 0.95)", "s", _time_to_form)]
    rows += [
        Figure(f"inside fraction at t={t:g}", "", _at("inside_fraction", t)) for t in _check_times(scenario)
    ]
    rows += [
        Figure("min distance", "m", lambda r: float(np.nanmin(r.metrics["min_distance"]))),
        Figure(
            "robot-robot contact samples",
            "",
            lambda r: float(np.count_nonzero(r.metrics["robot_robot_contacts"])),
        ),
        Figure(
            "robot-wall contact samples",
            "",
            lambda r: float(np.count_nonzero(r.metrics["robot_wall_contacts"])),
        ),
        Figure("robots that entered a wall", "", _wall_crossers),
        Figure("saturation time (robot-mean)", "s", lambda r: _integral(r, "saturated_fraction")),
        Figure("mean consensus error", "m/s", lambda r: _mean(r.metrics["consensus_error"])),
        Figure("mean speed error", "m/s", lambda r: _mean(r.metrics["mean_speed_error"])),
        Figure("mean estimation error", "m/s^2", lambda r: _mean(r.metrics["estimation_error"])),
    ]
    rows += [
        Figure(
            "control effort (integral of mean |u|^2)", "m^2/s^3", lambda r: _integral(r, "control_effort")
        ),
        Figure(
            "contact impulse (integral of total normal force)", "N s", lambda r: _integral(r, "contact_force")
        ),
    ]
    rows.append(Figure("completed", "", lambda r: float(r.status == "completed")))
    rows.append(Figure("passed its checks", "", lambda r: float(r.passed)))
    return rows


def divergence(contact: RunResult, ideal: RunResult) -> tuple[FloatArray, FloatArray, FloatArray]:
    """times (T,), mean and max over robots of |p_contact - p_ideal| (T,), m, on the common samples."""
    t = min(len(contact.times), len(ideal.times))
    gap = np.linalg.norm(contact.positions[:t] - ideal.positions[:t], axis=2)  # (T, N)
    return contact.times[:t], gap.mean(axis=1), gap.max(axis=1)


@dataclass
class Comparison:
    """Per seed and dynamics, each figure's value; plus the divergence of the runs over time."""

    scenario: Scenario
    seeds: list[int]
    rows: list[Figure]
    values: dict[str, NDArray[np.float64]]  # dynamics -> (seeds, rows)
    divergence_onset: list[float]  # per seed: first t with mean divergence >= DIVERGENCE_MATTERS
    divergence_max: list[float]  # per seed, m
    first: dict[str, RunResult]  # the runs of the first seed
    interrupted: bool = False  # Ctrl-C or SIGTERM stopped it: ``seeds`` are those done before

    def table(self) -> list[dict[str, Any]]:
        out = []
        for k, row in enumerate(self.rows):
            entry: dict[str, Any] = {"figure": row.name, "unit": row.unit}
            for dyn in DYNAMICS:
                col = self.values[dyn][:, k]
                entry[f"{dyn}_mean"] = _num(np.nanmean(col)) if np.isfinite(col).any() else None
                entry[f"{dyn}_std"] = _num(np.nanstd(col)) if np.isfinite(col).any() else None
            diff = self.values["contact"][:, k] - self.values["ideal"][:, k]
            entry["difference_mean"] = _num(np.nanmean(diff)) if np.isfinite(diff).any() else None
            out.append(entry)
        return out


def _num(x: float | np.floating[Any]) -> float:  # np.nanmean's numpy scalars too
    return round(float(x), 6)


def _run(scenario: Scenario, dynamics: str, seed: int, step: StepName, controller: str | None) -> RunResult:
    """One run of a comparison; a run that Ctrl-C or SIGTERM stopped inside its step loop (which
    ends it as interrupted) raises KeyboardInterrupt, as one stopped outside it does."""
    result = run_scenario(scenario, dynamics=dynamics, seed=seed, step=step,  # type: ignore[arg-type]
                          controller=controller)
    if result.status == "interrupted":
        raise KeyboardInterrupt
    return result


def _stopped_at(whole: int) -> None:
    """A comparison the user stopped keeps the ``whole`` seeds done; with none there is no table
    to keep, and the interrupt goes on up."""
    if whole == 0:
        raise KeyboardInterrupt


def compare(
    scenario: Scenario, seeds: Sequence[int], progress: Callable[[str], None] | None = None,
    step: StepName = "compiled",
    controller: str | None = None,
) -> Comparison:
    """Run every seed in both dynamics and collect the comparison (``step``: the paper law's
    control step; ``controller``: a spec of :func:`swarm_mj.law.registry.load_controller`, None is
    the paper law)."""
    rows = figures(scenario)
    values = {dyn: np.full((len(seeds), len(rows)), np.nan) for dyn in DYNAMICS}
    onset, worst = [], []
    first: dict[str, RunResult] = {}
    whole = 0  # seeds wholly done
    for s, seed in enumerate(seeds):
        try:  # an interrupt anywhere in a seed (a run, its bookkeeping, the progress line) ends here
            runs = {dyn: _run(scenario, dyn, seed, step, controller) for dyn in DYNAMICS}
            for dyn, result in runs.items():
                values[dyn][s] = [row.read(result) for row in rows]
            t, mean_gap, max_gap = divergence(runs["contact"], runs["ideal"])
            hit = np.flatnonzero(mean_gap >= DIVERGENCE_MATTERS)
            onset.append(float(t[hit[0]]) if len(hit) else float("nan"))
            worst.append(float(max_gap.max()) if len(max_gap) else float("nan"))
            if s == 0:
                first = runs
            whole = s + 1  # this seed is in the table from here on
            if progress:
                progress(
                    f"seed {seed}: contact {runs['contact'].status}, ideal {runs['ideal'].status}, "
                    f"max divergence {worst[-1]:.3g} m"
                )
        except KeyboardInterrupt:
            _stopped_at(whole)
            break
    onset, worst = onset[:whole], worst[:whole]
    values = {dyn: v[:whole] for dyn, v in values.items()}
    return Comparison(scenario, list(seeds[:whole]), rows, values, onset, worst, first,
                      interrupted=whole < len(seeds))


def format_table(cmp: Comparison) -> str:
    """The table as aligned text: mean ± spread per dynamics and the mean difference."""

    def cell(mean: float | None, std: float | None) -> str:
        return "-" if mean is None else f"{mean:.4g} ± {std:.2g}"

    header = ["figure", "contact", "ideal", "contact - ideal"]
    body = [
        [
            e["figure"] + (f" ({e['unit']})" if e["unit"] else ""),
            cell(e["contact_mean"], e["contact_std"]),
            cell(e["ideal_mean"], e["ideal_std"]),
            "-" if e["difference_mean"] is None else f"{e['difference_mean']:+.4g}",
        ]
        for e in cmp.table()
    ]
    onset = [x for x in cmp.divergence_onset if np.isfinite(x)]
    body.append(
        [
            "divergence: max |p_c - p_i| (m)",
            f"{np.nanmean(cmp.divergence_max):.4g} ± {np.nanstd(cmp.divergence_max):.2g}",
            "",
            "",
        ]
    )
    body.append(
        [
            f"divergence: first t with mean >= {DIVERGENCE_MATTERS} m (s)",
            f"{np.mean(onset):.4g} ({len(onset)}/{len(cmp.seeds)} seeds)" if onset else "never",
            "",
            "",
        ]
    )
    widths = [max(len(r[k]) for r in [header, *body]) for k in range(4)]
    lines = [
        "  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip() for row in [header, *body]
    ]
    return "\n".join(lines)


def _csv_text(table: list[dict[str, Any]]) -> str:
    """The table as CSV text, one row per dict, columns in the first row's order."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=list(table[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows(table)
    return buffer.getvalue()


def _per_seed(rows: list[Any], values: FloatArray) -> dict[str, list[float | None]]:
    """Each row's value for every seed (JSON null where undefined); ``values`` is (seeds, rows)."""
    return {row.name: [_num(x) if np.isfinite(x) else None for x in values[:, k]]
            for k, row in enumerate(rows)}


def write_outputs(cmp: Comparison, out_dir: str | Path, record_every: int = 1) -> list[Path]:
    """table.csv, table.json, compare.rrd (first seed, both runs) and metrics.png (if matplotlib).

    Each output is written atomically and on its own: one that fails does not stop the others.

    Raises:
        OutputsNotWritten: Some outputs failed (it lists them and the ones written).
    """
    from swarm_mj.outputs.record import write_comparison_rrd

    out = Path(out_dir)
    table = cmp.table()
    doc = {
        "scenario": cmp.scenario.name,
        "seeds": cmp.seeds,
        "table": table,
        "per_seed": {dyn: _per_seed(cmp.rows, cmp.values[dyn]) for dyn in DYNAMICS},
        "divergence_max_m": [_num(x) for x in cmp.divergence_max],
        "divergence_onset_s": [_num(x) if np.isfinite(x) else None for x in cmp.divergence_onset],
        "scenario_text": cmp.scenario.source,
    }

    def plot(path: Path) -> Path | None:
        try:
            return plot_metrics(cmp, path)
        except RuntimeError:
            return None  # matplotlib is optional; the table and recording are the result

    return _write_each((
        (out / "table.csv", lambda p: write_text(p, _csv_text(table))),
        (out / "table.json", lambda p: write_text(p, json.dumps(doc, indent=2))),
        (out / "compare.rrd", lambda p: write_comparison_rrd(cmp.first, p, record_every)),
        (out / "metrics.png", plot),
    ))


def _write_each(outputs: Iterable[tuple[Path, Callable[[Path], object]]]) -> list[Path]:
    """Write each output on its own, so that one that fails (a full disk) leaves the others
    written; a writer that returns None wrote nothing (an optional output it could not make).

    Raises:
        OutputsNotWritten: Some failed (it lists them and the ones written).
    """
    written: list[Path] = []
    failed: list[tuple[Path, str]] = []
    for path, write in outputs:
        try:
            if write(path) is not None:
                written.append(path)
        except OSError as err:
            failed.append((path, reason(err)))
    if failed:
        raise OutputsNotWritten(failed, written)
    return written


def plot_metrics(cmp: Comparison, path: Path) -> Path:
    """Key metrics of the first seed over time in both dynamics, and their divergence."""
    try:
        import matplotlib
    except ImportError as exc:
        raise RuntimeError("the plot needs matplotlib: pip install 'swarm_mj[plot]'") from exc
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    runs = cmp.first
    panels = [
        ("inside_fraction", "inside fraction"),
        ("min_distance", "min distance (m)"),
        ("robot_robot_contacts", "robot-robot contacts"),
        ("mean_speed_error", "mean |v - v_r| (m/s)"),
    ]
    fig, axes = plt.subplots(3, 2, figsize=(10, 9), sharex=True)
    for ax, (metric, label) in zip(axes.flat, panels, strict=False):
        for dyn, style in (("contact", "-"), ("ideal", "--")):
            ax.plot(runs[dyn].times, runs[dyn].metrics[metric], style, label=dyn)
        ax.set_ylabel(label)
        ax.legend()
    if "min_distance" in runs["contact"].metrics:
        axes.flat[1].axhline(2 * cmp.scenario.robots.radius, color="k", lw=0.8, ls=":")
    t, mean_gap, max_gap = divergence(runs["contact"], runs["ideal"])
    axes.flat[4].plot(t, mean_gap, label="mean")
    axes.flat[4].plot(t, max_gap, label="max")
    axes.flat[4].set_ylabel("|p_contact - p_ideal| (m)")
    axes.flat[4].legend()
    axes.flat[5].plot(
        runs["contact"].times, runs["contact"].metrics["robot_wall_contacts"], label="contact: robot-wall"
    )
    axes.flat[5].plot(
        runs["ideal"].times, runs["ideal"].metrics["wall_penetrations"], "--", label="ideal: in a wall"
    )
    axes.flat[5].set_ylabel("wall")
    axes.flat[5].legend()
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    fig.suptitle(f"{cmp.scenario.name}, seed {cmp.seeds[0]}: contact vs ideal")
    fig.tight_layout()
    try:
        with atomic_path(path) as tmp, open(tmp, "xb") as fh:
            fig.savefig(fh, format="png", dpi=90)
    finally:
        plt.close(fig)
    return path


@dataclass
class ControllerComparison:
    """Per controller and dynamics, each figure's value per seed."""

    scenario: Scenario
    seeds: list[int]
    controllers: list[str]
    dynamics: list[str]
    rows: list[Figure]
    values: dict[tuple[str, str], NDArray[np.float64]]  # (controller, dynamics) -> (seeds, rows)
    interrupted: bool = False  # Ctrl-C or SIGTERM stopped it: ``seeds`` are those done before

    def table(self) -> list[dict[str, Any]]:
        """One entry per (dynamics, figure): mean and spread per controller, and first - second."""
        out = []
        for dyn in self.dynamics:
            for k, row in enumerate(self.rows):
                entry: dict[str, Any] = {"dynamics": dyn, "figure": row.name, "unit": row.unit}
                for name in self.controllers:
                    col = self.values[(name, dyn)][:, k]
                    finite = np.isfinite(col).any()
                    entry[f"{name}_mean"] = _num(np.nanmean(col)) if finite else None
                    entry[f"{name}_std"] = _num(np.nanstd(col)) if finite else None
                if len(self.controllers) >= 2:
                    a, b = self.controllers[:2]
                    diff = self.values[(a, dyn)][:, k] - self.values[(b, dyn)][:, k]
                    entry["difference_mean"] = _num(np.nanmean(diff)) if np.isfinite(diff).any() else None
                out.append(entry)
        return out


def compare_controllers(
    scenario: Scenario, seeds: Sequence[int], controllers: Sequence[str],
    dynamics: Sequence[str] = DYNAMICS, progress: Callable[[str], None] | None = None,
) -> ControllerComparison:
    """Run every seed under every controller (specs of :func:`swarm_mj.law.registry.load_controller`,
    a fresh controller per run) in every dynamics, from the same initial states."""
    rows = figures(scenario)
    values = {(c, d): np.full((len(seeds), len(rows)), np.nan) for c in controllers for d in dynamics}
    whole = 0  # seeds wholly done
    for s, seed in enumerate(seeds):
        try:  # an interrupt anywhere in a seed ends the comparison with the seeds before it
            notes = []
            for name in controllers:
                for dyn in dynamics:
                    result = _run(scenario, dyn, seed, "compiled", name)
                    values[(name, dyn)][s] = [row.read(result) for row in rows]
                    verdict = "PASS" if result.passed else "FAIL"
                    notes.append(f"{name}/{dyn} {verdict if result.status == 'completed' else result.status}")
            whole = s + 1  # this seed is in the table from here on
            if progress:
                progress(f"seed {seed}: " + ", ".join(notes))
        except KeyboardInterrupt:
            _stopped_at(whole)
            break
    values = {key: v[:whole] for key, v in values.items()}
    return ControllerComparison(scenario, list(seeds[:whole]), list(controllers), list(dynamics), rows,
                                values, interrupted=whole < len(seeds))


def format_controller_table(cmp: ControllerComparison) -> str:
    """The table as aligned text: per dynamics, mean ± spread per controller and first - second."""
    names = cmp.controllers
    header = ["figure", *names] + ([f"{names[0]} - {names[1]}"] if len(names) >= 2 else [])
    lines = []
    table = cmp.table()
    for dyn in cmp.dynamics:
        body = []
        for e in (e for e in table if e["dynamics"] == dyn):
            cells = [e["figure"] + (f" ({e['unit']})" if e["unit"] else "")]
            cells += ["n/a" if e[f"{n}_mean"] is None else f"{e[f'{n}_mean']:.4g} ± {e[f'{n}_std']:.2g}"
                      for n in names]
            if len(names) >= 2:
                cells.append("-" if e["difference_mean"] is None else f"{e['difference_mean']:+.4g}")
            body.append(cells)
        widths = [max(len(r[k]) for r in [header, *body]) for k in range(len(header))]
        lines.append(f"[{dyn} dynamics]")
        lines += ["  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip()
                  for row in [header, *body]]
    return "\n".join(lines)


def write_controller_outputs(cmp: ControllerComparison, out_dir: str | Path) -> list[Path]:
    """table.csv and table.json (with every seed's values) for a controller comparison."""
    out = Path(out_dir)
    table = cmp.table()
    doc = {
        "scenario": cmp.scenario.name,
        "seeds": cmp.seeds,
        "controllers": cmp.controllers,
        "dynamics": cmp.dynamics,
        "table": table,
        "per_seed": {f"{name}/{dyn}": _per_seed(cmp.rows, cmp.values[(name, dyn)])
                     for name in cmp.controllers for dyn in cmp.dynamics},
        "scenario_text": cmp.scenario.source,
    }
    return _write_each((
        (out / "table.csv", lambda p: write_text(p, _csv_text(table))),
        (out / "table.json", lambda p: write_text(p, json.dumps(doc, indent=2))),
    ))

"""Command line: ``swarm-mj run|compare|sweep|bench|model|validate|list|presets|...``.

A thin layer over the library.

Exit codes: 0 success, 1 an expectation failed or the run diverged / was interrupted, 2 bad input.
"""

from __future__ import annotations

import argparse
import csv
import importlib.util
import json
import math
import re
import signal
import sys
import traceback
import zipfile
from collections.abc import Callable, Sequence
from pathlib import Path
from types import FrameType
from typing import TYPE_CHECKING, Any

from swarm_mj.cli.parser import build_parser
from swarm_mj.cli.progress import Progress
from swarm_mj.files.atomic import OutputsNotWritten, output_problem, reason, write_text
from swarm_mj.files.inputs import LIMITS, InputError, check_regular, clip
from swarm_mj.law.registry import load_controller
from swarm_mj.scenario.load import check_run, load_scenario, parse_scenario
from swarm_mj.scenario.registry import SCENARIO_DIR, scenario_path
from swarm_mj.scenario.schema import Scenario, ScenarioError
from swarm_mj.types import EXIT_BAD_INPUT, EXIT_FAILED, EXIT_OK

if TYPE_CHECKING:
    from swarm_mj.law.params import ControllerParams
    from swarm_mj.run.loop import ProgressFn, RunResult


# Seconds of wall time between progress reports of one run: often for a bar, rarely for logs.
BAR_EVERY, LINE_EVERY = 0.2, 2.0

SWEEP_COLUMNS = ("seed", "dynamics", "passed")  # what --summarize reads from every sweep CSV



def _run_progress(name: str, dynamics: str, duration: float) -> tuple[Progress, ProgressFn]:
    """A bar over simulated time on a terminal, else a plain line every report."""
    bar = Progress(f"{name} [{dynamics}]", duration, "sim s")

    def report(t: float, total: float, sample: dict[str, float]) -> None:
        values = f"inside={sample['inside_fraction']:.2f}  min_dist={sample['min_distance']:.2f} m"
        bar.update(round(t, 2), values,
                   plain=f"{name} [{dynamics}] t={t:6.2f}/{total:g} s ({100 * t / total:3.0f}%)  {values}")

    return bar, report


def _write_json(path: Path, doc: object) -> None:
    """Write atomically: a crash never leaves a half-written summary under the final name."""
    write_text(path, json.dumps(doc, indent=2))


def _panel_times(asked: list[float] | None, run: Any) -> list[float] | None:
    """The figure's panel times: those asked for, else the scenario's ``figure_times`` that the run
    (a :class:`~swarm_mj.run.loop.RunResult` or a saved one) reached, else None (four evenly spaced)."""
    if asked:
        return asked
    end = float(run.times[-1]) if len(run.times) else 0.0  # a shortened run draws what it has
    return [t for t in run.scenario.figure_times or () if t <= end] or None


def _check_outputs(*outputs: tuple[str, Path | None], directory: bool = False) -> None:
    """Refuse, before any simulation, an output that cannot be written: a read-only folder, a folder
    given as the file, a path under a regular file, one file named by two flags."""
    seen: dict[Path, str] = {}
    for flag, path in outputs:
        if path is None:
            continue
        problem = output_problem(path, directory=directory)
        if problem:
            raise ScenarioError(f"{flag} {path}: {problem}")
        key = path.resolve()
        if key in seen:
            raise ScenarioError(f"{flag} {path}: the same file as {seen[key]}; give each output its own")
        seen[key] = flag


def _write_failed(flag: str, path: Path, err: BaseException, others: bool = True) -> None:
    """The one line that reports an output that could not be written."""
    kept = "; the other outputs are kept" if others else ""
    print(f"swarm-mj: error: {flag} {path}: not written ({reason(err)}){kept}", file=sys.stderr)


def _overrides(pairs: list[str]) -> dict[str, str]:
    out = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep:
            raise ScenarioError(f"--set {pair}: write KEY=VALUE, e.g. controller.k_v=1.3")
        out[key.strip()] = value
    return out


def cmd_run(args: argparse.Namespace) -> int:
    scenario = load_scenario(scenario_path(args.scenario), _overrides(args.overrides))
    check_run(scenario, args.seed, args.duration, flags=("--seed", "--duration", "--dynamics"))
    _check_outputs(("--summary", args.summary), ("--rrd", args.rrd), ("--save", args.save),
                   ("--figure", args.figure), ("--video", args.video))
    for flag, path, module, extra in (("--figure", args.figure, "matplotlib", "plot"),
                                      ("--video", args.video, "imageio_ffmpeg", "video")):
        if path is not None and importlib.util.find_spec(module) is None:
            raise ScenarioError(f"{flag}: needs {module}: pip install 'swarm_mj[{extra}]'")
    if args.controller is not None:
        load_controller(args.controller)  # a bad spec is one line of bad input before any run
    if args.seeds:
        for flag, path in (("--rrd", args.rrd), ("--figure", args.figure), ("--video", args.video),
                           ("--save", args.save)):
            if path is not None:  # refused, not silently dropped
                raise ScenarioError(f"{flag}: writes one run's output, not with --seeds; run the seed "
                                    "to look at with --seed")
        return _run_seeds(args, scenario)
    return _run_one(args, scenario)


def _run_seeds(args: argparse.Namespace, scenario: Scenario) -> int:
    """One row per seed: the observed value of every check; exit 1 if any seed fails."""
    from swarm_mj.run.loop import run_scenario

    bar = None if args.quiet else Progress(f"{scenario.name} seeds", len(args.seeds), "seeds")
    done: list[tuple[dict[str, object], list[str]]] = []  # (summary, table row) of each seed run
    for k, seed in enumerate(args.seeds):
        try:  # an interrupt anywhere in a seed (its run, the model build, the bookkeeping) ends here
            result = run_scenario(scenario, dynamics=args.dynamics, seed=seed, duration=args.duration,
                                  step=args.step, controller=_controller(args.controller))
            cells = ["-" if c.observed is None else "n/a" if not c.applicable
                     else f"{c.observed:.3g}{'' if c.passed else '!'}" for c in result.checks]
            done.append((_summary(result, args),  # one append: a seed is wholly in the table or not
                         [str(seed), result.status, *cells, "PASS" if result.passed else "FAIL"]))
            if bar is not None:
                passed = sum(r[-1] == "PASS" for _, r in done)
                bar.update(k + 1, f"{passed}/{k + 1} passed", force=True,
                           plain=f"seed {seed}: {done[-1][1][-1]} ({result.wall_time:.1f} s)")
        except KeyboardInterrupt:
            if not done:
                raise
            break
        if result.status == "interrupted":  # the user stopped it inside its step loop
            break
    summaries = [summary for summary, _ in done]
    rows = [row for _, row in done]
    if bar is not None:
        bar.close()
    header = ["seed", "status", *[c.expectation.text for c in result.checks], "result"]
    widths = [max(len(h), *(len(r[k]) for r in rows)) for k, h in enumerate(header)]
    print(f"{scenario.name}  dynamics={result.scenario.simulation.dynamics}  (! marks a failed check; "
          "values are the worst observed)")
    for row in [header, *rows]:
        print("  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)))
    for seed, summary in zip(args.seeds[: len(summaries)], summaries, strict=True):
        if summary["message"]:
            print(f"  seed {seed}: {summary['message']}")
    passed = sum(r[-1] == "PASS" for r in rows)
    print(f"{passed}/{len(rows)} seeds passed")
    if len(rows) < len(args.seeds):
        print(f"swarm-mj: interrupted: {len(rows)} of {len(args.seeds)} seeds run (the last one "
              "stopped part way if its status says interrupted)", file=sys.stderr)
    if args.summary:
        try:
            _write_json(args.summary, summaries)
        except OSError as err:
            _write_failed("--summary", args.summary, err, others=False)
            return EXIT_FAILED
    return EXIT_OK if passed == len(rows) == len(args.seeds) else EXIT_FAILED


def _run_one(args: argparse.Namespace, scenario: Scenario) -> int:
    from swarm_mj.run.loop import Simulation

    sim = Simulation(scenario, dynamics=args.dynamics, seed=args.seed, duration=args.duration,
                     step=args.step, controller=_controller(args.controller))
    sc = sim.scenario
    if args.quiet:
        result = sim.run()
    else:
        bar, report = _run_progress(sc.name, sc.simulation.dynamics, sc.simulation.duration)
        try:
            result = sim.run(progress=report, progress_every=BAR_EVERY if bar.bar else LINE_EVERY)
        finally:
            bar.close()
    outputs_ok = _write_outputs(args, result)
    print(f"{sc.name}  seed={sc.seed}  dynamics={sc.simulation.dynamics}  controller={sim.controller_name}  "
          f"status={result.status}  "
          f"simulated={result.times[-1] if len(result.times) else 0:.2f} s  wall={result.wall_time:.1f} s  "
          f"cpu={result.cpu_time:.1f} s")
    if result.message:
        print(f"  {result.message}")
    width = max((len(c.expectation.text) for c in result.checks), default=10)
    for c in result.checks:
        if not c.applicable:
            observed = f"n/a ({c.note or f'cannot fail in the {sc.simulation.dynamics} dynamics'})"
        elif c.observed is None:
            observed = "n/a (the run ended before)"
        else:
            observed = f"{c.observed:.4g} at t={c.observed_time:.2f} s"
        print(f"  {c.verdict:<4}  {c.expectation.text:<{width}}  worst: {observed}")
    if args.summary:
        try:
            _write_json(args.summary, _summary(result, args))
        except OSError as err:
            _write_failed("--summary", args.summary, err)
            outputs_ok = False
    print("PASSED" if result.passed else "FAILED")
    return EXIT_OK if result.passed and outputs_ok else EXIT_FAILED


def _controller(spec: str | None) -> object:
    """A fresh controller for one run (None: the paper law with the scenario's parameters)."""
    return None if spec is None else load_controller(spec)


def _summary(result: RunResult, args: argparse.Namespace) -> dict[str, object]:
    """The run's summary plus what the command line changed, so rerun-from can repeat it."""
    doc = result.summary()
    if getattr(args, "controller", None) is not None:
        doc["controller"] = args.controller
    doc["step"] = getattr(args, "step", "compiled")
    doc["overrides"] = _overrides(args.overrides)
    doc["duration"] = result.scenario.simulation.duration
    return doc


def cmd_compare(args: argparse.Namespace) -> int:
    from swarm_mj.studies.compare import compare, format_table, write_outputs

    scenario = load_scenario(scenario_path(args.scenario), _overrides(args.overrides))
    if args.controllers is not None:
        return _compare_controllers(args, scenario)
    if args.controller is not None:
        load_controller(args.controller)
    _check_outputs(("--out", args.out), directory=True)
    _check_outputs(*((f"--out {args.out}:", args.out / name) for name in
                     ("table.csv", "table.json", "compare.rrd", "metrics.png")))

    bar = Progress(f"{scenario.name} contact vs ideal", len(args.seeds), "seeds")
    progress = _seed_progress(bar, args.quiet)

    try:
        result = compare(scenario, args.seeds, progress, step=args.step, controller=args.controller)
    finally:
        bar.close()
    print(f"{scenario.name}: contact vs ideal over seeds {result.seeds[0]}-{result.seeds[-1]} "
          f"({len(result.seeds)} seeds; mean ± standard deviation)")
    print(format_table(result))
    code = _report_outputs(lambda: write_outputs(result, args.out, args.record_every), args.out)
    return _interrupted_note(result.seeds, args.seeds) if result.interrupted else code


def _interrupted_note(done: list[int], asked: list[int]) -> int:
    """Say that a multi-seed command was stopped and what its table covers; exit 1."""
    print(f"swarm-mj: interrupted during seed {asked[len(done)]}: the table covers the {len(done)} "
          f"seed(s) done before it", file=sys.stderr)
    return EXIT_FAILED


def _seed_progress(bar: Progress, quiet: bool) -> Callable[[str], None]:
    """A progress callback that advances ``bar`` by one seed per call (silent with --quiet)."""
    done = 0

    def progress(text: str) -> None:
        nonlocal done
        done += 1
        if not quiet:
            bar.update(done, text.partition(": ")[2], plain=text, force=True)

    return progress


def _report_outputs(write: Callable[[], list[Path]], out: Path) -> int:
    """Write the outputs and list them; a failed write is one line each and exit 1."""
    try:
        written = write()
    except OutputsNotWritten as err:
        for path in err.written:
            print(f"  wrote {path}")
        for path, why in err.failed:
            print(f"swarm-mj: error: --out {out}: {path.name} not written ({why})", file=sys.stderr)
        return EXIT_FAILED
    for path in written:
        print(f"  wrote {path}")
    return EXIT_OK


def _compare_controllers(args: argparse.Namespace, scenario: Scenario) -> int:
    """``compare --controllers A,B``: the same table, law against law, in each dynamics."""
    from swarm_mj.studies.compare import (
        compare_controllers,
        format_controller_table,
        write_controller_outputs,
    )

    names = [c.strip() for c in args.controllers.split(",") if c.strip()]
    if len(names) < 2 or len(set(names)) != len(names):
        raise ScenarioError(f"--controllers {clip(args.controllers, 60)}: give two or more different "
                            "controllers, e.g. paper,cheah2009")
    for name in names:
        load_controller(name, "--controllers")
    dynamics = [d.strip() for d in args.dynamics.split(",") if d.strip()]
    if not dynamics or set(dynamics) - {"contact", "ideal"} or len(set(dynamics)) != len(dynamics):
        raise ScenarioError(f"--dynamics {clip(args.dynamics, 60)}: use contact, ideal or contact,ideal")
    _check_outputs(("--out", args.out), directory=True)
    _check_outputs(*((f"--out {args.out}:", args.out / name) for name in ("table.csv", "table.json")))
    bar = Progress(f"{scenario.name} {' vs '.join(names)}", len(args.seeds), "seeds")
    progress = _seed_progress(bar, args.quiet)

    try:
        result = compare_controllers(scenario, args.seeds, names, dynamics, progress)
    finally:
        bar.close()
    print(f"{scenario.name}: {' vs '.join(names)} over seeds {result.seeds[0]}-{result.seeds[-1]} "
          f"({len(result.seeds)} seeds; mean ± standard deviation; n/a: the law does not provide it)")
    print(format_controller_table(result))
    code = _report_outputs(lambda: write_controller_outputs(result, args.out), args.out)
    return _interrupted_note(result.seeds, args.seeds) if result.interrupted else code


def cmd_sweep(args: argparse.Namespace) -> int:
    from swarm_mj.studies.sweep import parse_grid, summarize, sweep

    if args.summarize:
        _check_outputs(("--plot", args.plot))
        try:
            print(_summarize(args, summarize))
        except OSError as err:
            _write_failed("--plot", args.plot or args.summarize, err, others=False)
            return EXIT_FAILED
        return EXIT_OK
    if not args.scenario:
        raise ScenarioError("sweep: give a SCENARIO (or --summarize FILE.csv)")
    dynamics = [d.strip() for d in args.dynamics.split(",") if d.strip()]
    bad = [d for d in dynamics if d not in ("contact", "ideal")]
    if bad or not dynamics:
        raise ScenarioError(f"--dynamics {args.dynamics}: use contact, ideal or contact,ideal")
    path = scenario_path(args.scenario)
    text = load_scenario(path).source  # the file's own errors first, with their lines
    _check_outputs(("--out", args.out))
    grid = parse_grid(args.grid)
    runs = math.prod(len(values) for values in grid.values()) * len(args.seeds) * len(dynamics)
    if LIMITS["runs"].exceeded(runs):
        what = f"the grid, seeds and dynamics make {runs} runs"
        raise ScenarioError(f"sweep: {LIMITS['runs'].refusal(what)}")

    def warn(line: str) -> None:
        sys.stderr.write(line + "\n")

    bar = Progress(f"sweep {path.stem}", 1, "runs")

    def report(line: str) -> None:
        # sweep() reports "<finished>/<to do> runs ..." after each run; the bar reads those counts.
        counts = re.match(r"(\d+)/(\d+) runs", line)
        if counts and int(counts[2]) > 0:
            bar.total = int(counts[2])
            note = re.sub(r",? about \d+ s left", "", line[counts.end():]).strip(" ,")  # the bar has an ETA
            bar.update(int(counts[1]), note, plain=line, force=True)
        else:
            bar.update(0, line, plain=line, force=True)

    try:
        done, failed, skipped = sweep(text, str(path), grid, args.seeds, dynamics, args.out,
                                      args.workers, args.ray, None if args.quiet else report, warn,
                                      step=args.step)
    except OSError as err:
        print(f"swarm-mj: error: --out {args.out}: not written ({reason(err)}); the rows before it are "
              "kept: run the same command again to resume", file=sys.stderr)
        return EXIT_FAILED
    finally:
        bar.close()
    print(f"{done} runs done now, {skipped} already in {args.out}, {failed} failed or not passed")
    return EXIT_OK


def _bench_controller(overrides: dict[str, str], packed: bool) -> ControllerParams | None:
    """The law's parameters that ``bench --set`` asks for (None: the bench scenario's own). The bench
    builds its own scenario, so only the controller section's keys apply; with ``packed`` they
    apply over the packed law (its yield clearance, :data:`swarm_mj.studies.bench.PACKED_YIELD_CLEARANCE`)."""
    if not overrides:
        return None
    for key in overrides:
        if not key.startswith("controller."):
            raise ScenarioError(f"bench --set {clip(key, 60)}: only controller.KEY=VALUE applies (the "
                                "bench builds its own swarm, start and region)")
    from swarm_mj.studies.bench import PACKED_YIELD_CLEARANCE

    base = f"controller: {{apf_yield_clearance: {PACKED_YIELD_CLEARANCE!r}}}" if packed else "controller: {}"
    return parse_scenario(base, "bench --set", overrides).controller


def cmd_bench(args: argparse.Namespace) -> int:
    from swarm_mj.studies.bench import format_bench, run_bench, solver_jam, write_bench

    if args.solvers:
        for row in solver_jam():
            print(f"{row['solver']:6s} friction {row['friction']:.1f}  {row['physics_s'] * 1e6:7.1f} us/step"
                  f"  {row['contacts']:5.1f} contacts  {row['status']}")
        return EXIT_OK
    _check_outputs(("--out", args.out))
    overrides = _overrides(args.overrides)
    controller = _bench_controller(overrides, args.packed)
    try:
        doc = run_bench(args.robots, args.seconds, args.repeats, warmup=args.warmup,
                        progress=lambda text: sys.stderr.write(text + "\n"), packed=args.packed,
                        controller=controller, overrides=overrides)
    except RuntimeError as err:  # a run that stopped before its timed window: nothing to report
        print(f"swarm-mj bench: {err}", file=sys.stderr)
        return EXIT_FAILED
    print(format_bench(doc))
    try:
        print(f"  wrote {write_bench(doc, args.out)}")
    except OSError as err:
        _write_failed("--out", args.out, err, others=False)
        return EXIT_FAILED
    return EXIT_OK


def cmd_rerun_from(args: argparse.Namespace) -> int:
    """Repeat a run from its JSON summary alone and check that it gives the same final metrics."""
    from swarm_mj.run.loop import run_scenario
    from swarm_mj.scenario.summary import load_summary

    runs = load_summary(args.summary_file)  # every entry validated before the first run
    same = 0
    for record, scenario in runs:
        where = f"{args.summary_file}: controller"
        law = load_controller(record.controller, where) if record.controller else None
        result = run_scenario(scenario, dynamics=record.dynamics, seed=record.seed,
                              duration=record.duration, controller=law, step=record.step)
        again = result.summary()
        differs = sorted(name for name, value in record.final_metrics.items()
                         if again["final_metrics"].get(name) != value)
        status = "identical" if not differs and again["status"] == record.status else "DIFFERENT"
        same += status == "identical"
        print(f"{scenario.name} seed={record.seed} dynamics={record.dynamics}: {status}"
              + (f" ({', '.join(differs)})" if differs else ""))
    print(f"{same}/{len(runs)} runs reproduced exactly")
    return EXIT_OK if same == len(runs) else EXIT_FAILED


def _write_outputs(args: argparse.Namespace, result: RunResult) -> bool:
    """Everything asked for is written even when the run diverged or was interrupted, and each
    output on its own: one that fails (a full disk) is reported in one line and the others are
    still written. Returns whether all were written."""
    def save(path: Path) -> Path:
        from swarm_mj.outputs.arrays import save_run

        return save_run(result, path)

    def rrd(path: Path) -> Path:
        from swarm_mj.outputs.record import write_rrd  # imports rerun: only when asked for

        return write_rrd(result, path, args.record_every)

    def figure(path: Path) -> Path:
        from swarm_mj.outputs.figure import draw_figure

        return draw_figure(result, path, times)

    def video(path: Path) -> Path:
        from swarm_mj.outputs.video import write_video

        return write_video(result, path, view=args.video_view)

    times = _panel_times(args.panel_times, result)
    outputs = (
        ("--save", args.save, "saved arrays to", save),
        ("--rrd", args.rrd, "wrote recording", rrd),
        ("--figure", args.figure, "drew figure", figure),
        ("--video", args.video, "wrote video", video),
    )
    ok = True
    for flag, path, verb, write in outputs:
        if path is None:
            continue
        try:
            print(f"  {verb} {write(path)}")
        except OSError as err:
            _write_failed(flag, path, err)
            ok = False
        except (RuntimeError, ValueError) as err:  # the run cannot be drawn (no samples)
            print(f"swarm-mj: error: {flag} {path}: not written ({err})", file=sys.stderr)
            ok = False
    return ok


def cmd_figure(args: argparse.Namespace) -> int:
    from swarm_mj.outputs.arrays import load_run
    from swarm_mj.outputs.figure import draw_figure

    _check_saved_run(args.saved)
    _check_outputs(("-o", args.output))
    try:
        run = load_run(args.saved)
    except (ValueError, KeyError, IndexError, TypeError, OSError, EOFError, zipfile.BadZipFile) as err:
        if isinstance(err, ValueError) and str(err).startswith(str(args.saved)):
            raise ScenarioError(clip(str(err), 200)) from None  # load_run's own message names the file
        raise ScenarioError(f"{args.saved}: not a run saved with 'swarm-mj run --save' "
                            f"({type(err).__name__}: {clip(str(err), 80)})") from None
    try:
        print(f"drew figure {draw_figure(run, args.output, _panel_times(args.panel_times, run))}")
    except OSError as err:
        _write_failed("-o", args.output, err, others=False)
        return EXIT_FAILED
    except (RuntimeError, ValueError, IndexError) as err:
        raise ScenarioError(f"{args.saved}: {clip(str(err), 160)}") from None
    return EXIT_OK


def _check_saved_run(path: Path) -> None:
    """A regular zip file whose arrays fit the memory limit, before numpy reads any of it."""
    check_regular(path, "saved run (.npz)")
    try:
        with zipfile.ZipFile(path) as z:
            size = sum(info.file_size for info in z.infolist())
    except (zipfile.BadZipFile, OSError, EOFError) as err:
        raise ScenarioError(f"{path}: not a run saved with 'swarm-mj run --save' "
                            f"({clip(str(err), 80)})") from None
    memory = LIMITS["memory_mb"]
    if memory.exceeded(size / 1e6):
        raise ScenarioError(f"{path}: {memory.refusal(f'its arrays hold {size / 1e6:.0f} MB')}")


def _summarize(args: argparse.Namespace, summarize: Callable[..., str]) -> str:
    """``sweep --summarize``: a CSV that is not a sweep's is one line of bad input, not a traceback."""
    path = args.summarize
    check_regular(path, "sweep CSV")
    results = LIMITS["results_bytes"]
    if results.exceeded(path.stat().st_size):
        raise ScenarioError(f"{path}: {results.refusal(f'{path.stat().st_size} bytes')}")
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            header = next(csv.reader(fh), [])
    except UnicodeDecodeError:
        raise ScenarioError(f"{path}: not a text file (it is not valid UTF-8)") from None
    except csv.Error as err:
        raise ScenarioError(f"{path}: not a sweep CSV ({clip(str(err), 80)})") from None
    lacking = [column for column in SWEEP_COLUMNS if column not in header]
    if lacking:
        raise ScenarioError(f"{path}: not a sweep CSV (it lacks {', '.join(lacking)}; its header is "
                            f"{clip(','.join(header), 60)!r})")
    try:
        return summarize(path, args.metric, args.plot_param, args.plot)
    except InputError:
        raise
    except UnicodeDecodeError:
        raise ScenarioError(f"{path}: not a text file (it is not valid UTF-8)") from None
    except KeyError as err:
        raise ScenarioError(f"{path}: not a sweep CSV (no column {clip(str(err.args[0]), 40)!r})") from None
    except (ValueError, IndexError, csv.Error) as err:
        raise ScenarioError(f"{path}: not a sweep CSV ({clip(str(err), 80)})") from None


def cmd_model(args: argparse.Namespace) -> int:
    from swarm_mj.world.model import write_model

    scenario = load_scenario(scenario_path(args.scenario))
    _check_outputs(("-o", args.output))
    try:
        path = write_model(scenario, args.output)
    except OSError as err:
        _write_failed("-o", args.output, err, others=False)
        return EXIT_FAILED
    print(f"wrote {path}")
    return EXIT_OK


def cmd_validate(args: argparse.Namespace) -> int:
    from swarm_mj.world.model import build_spec

    for name in args.scenarios:
        scenario = load_scenario(scenario_path(name))
        build_spec(scenario).compile()
        print(f"ok  {name}  ({scenario.robots.count} robots, {scenario.simulation.duration:g} s)")
    return EXIT_OK


def cmd_list(args: argparse.Namespace) -> int:
    for path in sorted(SCENARIO_DIR.glob("*.yaml")):
        try:
            desc = load_scenario(path).description
        except ScenarioError as err:
            desc = f"(invalid: {err})"
        print(f"{path.stem:<20} {desc}")
    return EXIT_OK


def cmd_presets(args: argparse.Namespace) -> int:
    from swarm_mj.law.presets import PRESETS, format_differences

    print("presets: " + ", ".join(PRESETS) + " (shipped is the default)")
    print(format_differences("shipped", "paper_literal"))
    return EXIT_OK


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    handlers = {"run": cmd_run, "model": cmd_model, "validate": cmd_validate, "list": cmd_list,
                "presets": cmd_presets, "figure": cmd_figure, "rerun-from": cmd_rerun_from,
                "compare": cmd_compare, "bench": cmd_bench, "sweep": cmd_sweep}
    try:
        return handlers[args.command](args)
    except InputError as err:
        if args.debug:
            traceback.print_exc()
        print(f"swarm-mj: error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:  # outside the step loop (while loading or building): nothing to keep
        print("swarm-mj: interrupted", file=sys.stderr)
        return EXIT_FAILED


def _sigterm(signum: int, frame: FrameType | None) -> None:
    raise KeyboardInterrupt  # the step loop stops at the next step and keeps what it recorded


def entry() -> None:
    signal.signal(signal.SIGTERM, _sigterm)
    sys.exit(main())


if __name__ == "__main__":
    entry()

"""Command line: ``swarm-mj run|model|validate|list``. A thin layer over the library.

Exit codes: 0 success, 1 an expectation failed or the run diverged / was interrupted, 2 bad input.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path
from types import FrameType
from typing import TYPE_CHECKING

from swarm_mj.config import SCENARIO_DIR, Scenario, ScenarioError, load_scenario, scenario_path

if TYPE_CHECKING:
    from swarm_mj.sim import RunResult

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # argparse prints usage and exits 2; keep it one line
        self.exit(EXIT_BAD_INPUT, f"swarm-mj: error: {message} (see --help)\n")


def _parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="swarm-mj",
        description="Region-based shape control of a robot swarm with an adaptive RBF network "
        "(Lan et al. 2018), simulated in MuJoCo. SCENARIO is a YAML file or the name of a "
        f"shipped scenario in {SCENARIO_DIR.name}/ (see 'swarm-mj list').",
    )
    p.add_argument("--debug", action="store_true", help="show Python tracebacks on errors")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=_Parser)

    run = sub.add_parser("run", help="run a scenario, check its expectations, print a summary",
                         description="Run a scenario in MuJoCo, print a summary table of its "
                         "expectations and exit 1 if one fails or the run diverges.")
    run.add_argument("scenario", metavar="SCENARIO")
    run.add_argument("--dynamics", choices=["contact", "ideal"],
                     help="contact: robots and walls touch; ideal: contacts disabled (default: the "
                     "scenario's simulation.dynamics)")
    run.add_argument("--seed", type=int, help="seed of the initial state (default: the scenario's)")
    run.add_argument("--seeds", type=_seed_list, metavar="LIST",
                     help="run several seeds, e.g. 0-9 or 0,4,7, and print one row per seed")
    run.add_argument("--duration", type=float, help="simulated seconds (default: the scenario's)")
    run.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="overrides",
                     help="override a scenario value, e.g. --set controller.network=false (repeatable)")
    run.add_argument("--summary", type=Path, metavar="FILE", help="write a JSON summary here")
    run.add_argument("--rrd", type=Path, metavar="FILE.rrd",
                     help="write a rerun recording (headless); open it later with 'rerun FILE.rrd'")
    run.add_argument("--record-every", type=int, default=1, metavar="K",
                     help="record every K-th control step in the .rrd (default: 1, every step)")
    run.add_argument("--figure", type=Path, metavar="FILE.png",
                     help="draw a paper-style figure (4 panels; needs the 'plot' extra)")
    run.add_argument("--panel-times", type=_float_list, metavar="T1,T2,..",
                     help="times of the figure's panels, s (default: the scenario's figure_times)")
    run.add_argument("--video", type=Path, metavar="FILE.mp4",
                     help="write a short top-down video (needs the 'video' extra)")
    run.add_argument("--save", type=Path, metavar="FILE.npz",
                     help="save the raw arrays (positions, velocities, region, metrics) for later figures")
    run.add_argument("--quiet", action="store_true", help="no progress on stderr")

    fig = sub.add_parser("figure", help="draw a paper-style figure from a saved run (--save)",
                         description="Redraw the four-panel figure from a run saved with --save.")
    fig.add_argument("saved", type=Path, metavar="RUN.npz")
    fig.add_argument("-o", "--output", type=Path, required=True, metavar="FILE.png")
    fig.add_argument("--panel-times", type=_float_list, metavar="T1,T2,..",
                     help="times of the panels, s (default: four evenly spaced)")

    model = sub.add_parser("model", help="write a scenario's generated MJCF model",
                           description="Write the MJCF that swarm_mj builds for a scenario.")
    model.add_argument("scenario", metavar="SCENARIO")
    model.add_argument("-o", "--output", type=Path, required=True, metavar="FILE.xml")

    val = sub.add_parser("validate", help="check scenario files without running them",
                         description="Load each scenario strictly and build its model.")
    val.add_argument("scenarios", nargs="+", metavar="SCENARIO")

    sub.add_parser("list", help="list the shipped scenarios", description="List shipped scenarios.")

    cmp = sub.add_parser("compare", help="contact-aware against idealised dynamics, seed by seed",
                         description="Run each seed in both dynamics from the same initial state, "
                         "controller and disturbance; print a table (mean ± spread over seeds and the "
                         "difference) and write table.csv, table.json, compare.rrd (first seed, both "
                         "runs side by side) and metrics.png into --out.")
    cmp.add_argument("scenario", metavar="SCENARIO")
    cmp.add_argument("--seeds", type=_seed_list, default=[0], metavar="LIST", help="e.g. 0-9 (default: 0)")
    cmp.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="overrides",
                     help="override a scenario value (repeatable)")
    cmp.add_argument("--out", type=Path, default=Path("compare_out"), metavar="DIR",
                     help="output folder (default: compare_out)")
    cmp.add_argument("--record-every", type=int, default=1, metavar="K",
                     help="record every K-th control step in compare.rrd")
    cmp.add_argument("--quiet", action="store_true", help="no progress on stderr")

    sw = sub.add_parser("sweep", help="Cartesian product of parameter values x seeds x dynamics -> CSV",
                        description="Run every combination of --set values, seeds and dynamics in "
                        "parallel (worker processes, or Ray tasks with --ray), one CSV row per run; "
                        "rerunning the same command skips rows already in --out. With --summarize, "
                        "print pass rates and mean ± spread per parameter value of a finished CSV.")
    sw.add_argument("scenario", metavar="SCENARIO", nargs="?")
    sw.add_argument("--seeds", type=_seed_list, default=[0], metavar="LIST", help="e.g. 0-99")
    sw.add_argument("--set", action="append", default=[], metavar="KEY=V1,V2,...", dest="grid",
                    help="a parameter and its values, e.g. controller.k_v=1.0,1.3,2.0 (repeatable)")
    sw.add_argument("--dynamics", default="contact", metavar="LIST",
                    help="contact, ideal or contact,ideal (default: contact)")
    sw.add_argument("--workers", type=int, default=os.cpu_count() or 1, metavar="N",
                    help="worker processes (default: the number of CPUs)")
    sw.add_argument("--ray", metavar="ADDRESS", nargs="?", const="local",
                    help="run as Ray tasks: on the cluster at ADDRESS (e.g. ray://head:10001 or "
                    "auto), or on a local Ray instance without an address (needs the 'ray' extra)")
    sw.add_argument("--out", type=Path, default=Path("sweep.csv"), metavar="FILE.csv")
    sw.add_argument("--summarize", type=Path, metavar="FILE.csv", help="summarize a sweep's CSV")
    sw.add_argument("--metric", default="inside_fraction", help="metric to summarize (final value)")
    sw.add_argument("--plot", type=Path, metavar="FILE.png", help="with --summarize: plot --metric")
    sw.add_argument("--plot-param", metavar="KEY", help="parameter on the plot's x axis")
    sw.add_argument("--quiet", action="store_true", help="no progress on stderr")

    bench = sub.add_parser("bench", help="cost of the step loop over MuJoCo's bare mj_step",
                           description="Measure, per physics step and for each robot count, the bare "
                           "mj_step floor, the whole loop and its parts, and recording; print ratios to "
                           "the floor and write JSON with the machine and versions.")
    bench.add_argument("--robots", type=_seed_list, default=[100, 1000], metavar="LIST",
                       help="robot counts, e.g. 100,1000,10000 (default: 100,1000)")
    bench.add_argument("--seconds", type=float, default=1.0, help="simulated seconds per measured run")
    bench.add_argument("--repeats", type=int, default=3, help="repeats per size (medians are reported)")
    bench.add_argument("--out", type=Path, default=Path("bench.json"), metavar="FILE.json")
    bench.add_argument("--solvers", action="store_true",
                       help="instead: physics cost of CG and Newton in a jammed crowd (400 robots, "
                            "about 120 contacts), frictionless and with friction 0.5")

    again = sub.add_parser("rerun-from", help="repeat a run from its --summary JSON and compare",
                           description="Repeat the run(s) a summary describes (scenario text, seed, "
                           "dynamics, duration, --set overrides) and check the final metrics match.")
    again.add_argument("summary_file", type=Path, metavar="SUMMARY.json")
    return p


def _seed_list(text: str) -> list[int]:
    seeds: list[int] = []
    try:
        for part in text.split(","):
            lo, _, hi = part.partition("-")
            seeds.extend(range(int(lo), int(hi) + 1) if hi else [int(lo)])
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a seed list like 0-9 or 1,3,5") from None
    if not seeds:
        raise argparse.ArgumentTypeError(f"{text!r} names no seed")
    return seeds


def _float_list(text: str) -> list[float]:
    try:
        return [float(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a list of seconds like 10,20,30") from None


def _progress(name: str, dynamics: str):  # type: ignore[no-untyped-def]
    def report(t: float, duration: float, sample: dict[str, float]) -> None:
        sys.stderr.write(
            f"{name} [{dynamics}] t={t:6.2f}/{duration:g} s ({100 * t / duration:3.0f}%)  "
            f"inside={sample['inside_fraction']:.2f}  min_dist={sample['min_distance']:.2f} m\n"
        )
        sys.stderr.flush()

    return report


def _write_json(path: Path, doc: object) -> None:
    """Write atomically: a crash never leaves a half-written summary under the final name."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(json.dumps(doc, indent=2))
    tmp.replace(path)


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
    if args.duration is not None and not args.duration > 0:
        raise ScenarioError(f"--duration: {args.duration!r} must be a positive number of seconds")
    if args.seeds:
        return _run_seeds(args, scenario)
    return _run_one(args, scenario)


def _run_seeds(args: argparse.Namespace, scenario: Scenario) -> int:
    """One row per seed: the observed value of every check; exit 1 if any seed fails."""
    from swarm_mj.sim import run_scenario

    rows, summaries = [], []
    for seed in args.seeds:
        result = run_scenario(scenario, dynamics=args.dynamics, seed=seed, duration=args.duration)
        summaries.append(_summary(result, args))
        cells = ["-" if c.observed is None else "n/a" if not c.applicable
                 else f"{c.observed:.3g}{'' if c.passed else '!'}" for c in result.checks]
        rows.append([str(seed), result.status, *cells, "PASS" if result.passed else "FAIL"])
        if not args.quiet:
            sys.stderr.write(f"seed {seed}: {rows[-1][-1]} ({result.wall_time:.1f} s)\n")
    header = ["seed", "status", *[c.expectation.text for c in result.checks], "result"]
    widths = [max(len(h), *(len(r[k]) for r in rows)) for k, h in enumerate(header)]
    print(f"{scenario.name}  dynamics={result.scenario.simulation.dynamics}  (! marks a failed check; "
          "values are the worst observed)")
    for row in [header, *rows]:
        print("  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)))
    for seed, summary in zip(args.seeds, summaries, strict=True):
        if summary["message"]:
            print(f"  seed {seed}: {summary['message']}")
    passed = sum(r[-1] == "PASS" for r in rows)
    print(f"{passed}/{len(rows)} seeds passed")
    if args.summary:
        _write_json(args.summary, summaries)
    return EXIT_OK if passed == len(rows) else EXIT_FAILED


def _run_one(args: argparse.Namespace, scenario: Scenario) -> int:
    from swarm_mj.sim import Simulation

    sim = Simulation(scenario, dynamics=args.dynamics, seed=args.seed, duration=args.duration)
    sc = sim.scenario
    progress = None if args.quiet else _progress(sc.name, sc.simulation.dynamics)
    result = sim.run(progress=progress)
    _write_outputs(args, result)
    print(f"{sc.name}  seed={sc.seed}  dynamics={sc.simulation.dynamics}  status={result.status}  "
          f"simulated={result.times[-1] if len(result.times) else 0:.2f} s  wall={result.wall_time:.1f} s")
    if result.message:
        print(f"  {result.message}")
    width = max((len(c.expectation.text) for c in result.checks), default=10)
    for c in result.checks:
        if not c.applicable:
            observed = f"n/a (cannot fail in the {sc.simulation.dynamics} dynamics)"
        elif c.observed is None:
            observed = "n/a (the run ended before)"
        else:
            observed = f"{c.observed:.4g} at t={c.observed_time:.2f} s"
        print(f"  {c.verdict:<4}  {c.expectation.text:<{width}}  worst: {observed}")
    if args.summary:
        _write_json(args.summary, _summary(result, args))
    print("PASSED" if result.passed else "FAILED")
    return EXIT_OK if result.passed else EXIT_FAILED


def _summary(result: RunResult, args: argparse.Namespace) -> dict[str, object]:
    """The run's summary plus what the command line changed, so rerun-from can repeat it."""
    doc = result.summary()
    doc["overrides"] = _overrides(args.overrides)
    doc["duration"] = result.scenario.simulation.duration
    return doc


def cmd_compare(args: argparse.Namespace) -> int:
    from swarm_mj.compare import compare, format_table, write_outputs

    scenario = load_scenario(scenario_path(args.scenario), _overrides(args.overrides))
    if args.record_every < 1:
        raise ScenarioError(f"--record-every: {args.record_every} must be >= 1")

    def progress(text: str) -> None:
        if not args.quiet:
            sys.stderr.write(text + "\n")

    result = compare(scenario, args.seeds, progress)
    print(f"{scenario.name}: contact vs ideal over seeds {args.seeds[0]}-{args.seeds[-1]} "
          f"({len(args.seeds)} seeds; mean ± standard deviation)")
    print(format_table(result))
    for path in write_outputs(result, args.out, args.record_every):
        print(f"  wrote {path}")
    return EXIT_OK


def cmd_sweep(args: argparse.Namespace) -> int:
    from swarm_mj.sweep import parse_grid, summarize, sweep

    if args.summarize:
        if not args.summarize.is_file():
            raise ScenarioError(f"{args.summarize}: no such sweep CSV")
        print(summarize(args.summarize, args.metric, args.plot_param, args.plot))
        return EXIT_OK
    if not args.scenario:
        raise ScenarioError("sweep: give a SCENARIO (or --summarize FILE.csv)")
    dynamics = [d.strip() for d in args.dynamics.split(",") if d.strip()]
    bad = [d for d in dynamics if d not in ("contact", "ideal")]
    if bad or not dynamics:
        raise ScenarioError(f"--dynamics {args.dynamics}: use contact, ideal or contact,ideal")
    if args.workers < 1:
        raise ScenarioError(f"--workers {args.workers}: must be >= 1")
    path = scenario_path(args.scenario)
    load_scenario(path)  # the file's own errors first, with their lines
    text = path.read_text()
    grid = parse_grid(args.grid)
    report = None if args.quiet else (lambda line: sys.stderr.write(line + "\n"))
    done, failed, skipped = sweep(text, str(path), grid, args.seeds, dynamics, args.out,
                                  args.workers, args.ray, report)
    print(f"{done} runs done now, {skipped} already in {args.out}, {failed} failed or not passed")
    return EXIT_OK


def cmd_bench(args: argparse.Namespace) -> int:
    from swarm_mj.bench import format_bench, run_bench, solver_jam, write_bench

    if args.solvers:
        for row in solver_jam():
            print(f"{row['solver']:6s} friction {row['friction']:.1f}  {row['physics_s'] * 1e6:7.1f} us/step"
                  f"  {row['contacts']:5.1f} contacts  {row['status']}")
        return EXIT_OK
    if args.seconds <= 0 or args.repeats < 1:
        raise ScenarioError("--seconds must be > 0 and --repeats >= 1")
    doc = run_bench(args.robots, args.seconds, args.repeats,
                    progress=lambda text: sys.stderr.write(text + "\n"))
    print(format_bench(doc))
    print(f"  wrote {write_bench(doc, args.out)}")
    return EXIT_OK


def cmd_rerun_from(args: argparse.Namespace) -> int:
    """Repeat a run from its JSON summary alone and check that it gives the same final metrics."""
    from swarm_mj.config import parse_scenario
    from swarm_mj.sim import run_scenario

    try:
        doc = json.loads(args.summary_file.read_text())
    except FileNotFoundError:
        raise ScenarioError(f"{args.summary_file}: no such summary file") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise ScenarioError(f"{args.summary_file}: not a JSON summary ({err})") from None
    docs = doc if isinstance(doc, list) else [doc]
    keys = ("scenario_text", "seed", "dynamics", "duration", "final_metrics")
    same = 0
    for k, entry in enumerate(docs):
        missing = [key for key in keys if not isinstance(entry, dict) or key not in entry]
        if missing:
            raise ScenarioError(f"{args.summary_file}: entry {k} lacks {', '.join(missing)}; "
                                "write summaries with 'swarm-mj run --summary'")
        overrides = {"name": json.dumps(entry.get("scenario", "")), **(entry.get("overrides") or {})}
        scenario = parse_scenario(entry["scenario_text"], f"{args.summary_file}[{k}].scenario_text",
                                  overrides)
        result = run_scenario(scenario, dynamics=entry["dynamics"], seed=entry["seed"],
                              duration=entry["duration"])
        again = result.summary()
        differs = sorted(name for name, value in entry["final_metrics"].items()
                         if again["final_metrics"].get(name) != value)
        status = "identical" if not differs and again["status"] == entry["status"] else "DIFFERENT"
        same += status == "identical"
        print(f"{scenario.name} seed={entry['seed']} dynamics={entry['dynamics']}: {status}"
              + (f" ({', '.join(differs)})" if differs else ""))
    print(f"{same}/{len(docs)} runs reproduced exactly")
    return EXIT_OK if same == len(docs) else EXIT_FAILED


def _write_outputs(args: argparse.Namespace, result: RunResult) -> None:
    """Everything asked for is written even when the run diverged or was interrupted."""
    if args.save:
        from swarm_mj.arrays import save_run

        print(f"  saved arrays to {save_run(result, args.save)}")
    if args.rrd:
        from swarm_mj.record import write_rrd

        if args.record_every < 1:
            raise ScenarioError(f"--record-every: {args.record_every} must be >= 1")
        print(f"  wrote recording {write_rrd(result, args.rrd, args.record_every)}")
    if args.figure:
        from swarm_mj.figure import draw_figure

        times = args.panel_times or result.scenario.figure_times or None
        if times:
            end = float(result.times[-1]) if len(result.times) else 0.0
            times = [t for t in times if t <= end] or None  # a shortened run draws what it has
        try:
            print(f"  drew figure {draw_figure(result, args.figure, times)}")
        except (RuntimeError, ValueError) as err:
            raise ScenarioError(f"--figure: {err}") from None
    if args.video:
        from swarm_mj.video import write_video

        try:
            print(f"  wrote video {write_video(result, args.video)}")
        except (RuntimeError, ValueError) as err:
            raise ScenarioError(f"--video: {err}") from None


def cmd_figure(args: argparse.Namespace) -> int:
    from swarm_mj.arrays import load_run
    from swarm_mj.figure import draw_figure

    if not args.saved.is_file():
        raise ScenarioError(f"{args.saved}: no such saved run")
    try:
        run = load_run(args.saved)
        print(f"drew figure {draw_figure(run, args.output, args.panel_times)}")
    except (RuntimeError, ValueError) as err:
        raise ScenarioError(f"{args.saved}: {err}") from None
    return EXIT_OK


def cmd_model(args: argparse.Namespace) -> int:
    from swarm_mj.model import write_model

    scenario = load_scenario(scenario_path(args.scenario))
    path = write_model(scenario, args.output)
    print(f"wrote {path}")
    return EXIT_OK


def cmd_validate(args: argparse.Namespace) -> int:
    from swarm_mj.model import build_spec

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


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    handlers = {"run": cmd_run, "model": cmd_model, "validate": cmd_validate, "list": cmd_list,
                "figure": cmd_figure, "rerun-from": cmd_rerun_from, "compare": cmd_compare,
                "bench": cmd_bench, "sweep": cmd_sweep}
    try:
        return handlers[args.command](args)
    except ScenarioError as err:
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

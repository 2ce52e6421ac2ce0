"""The command line's parser: every command, flag and help text, and the argument types that turn
flag values into checked numbers and lists (a bad value is one line and exit 2, never a traceback).
"""


from __future__ import annotations

import argparse
import math
import os
import re
from pathlib import Path
from typing import NoReturn

from swarm_mj.files.inputs import LIMITS, InputError, clip
from swarm_mj.scenario.registry import SCENARIO_DIR
from swarm_mj.scenario.schema import MAX_PANELS
from swarm_mj.types import EXIT_BAD_INPUT, STEPS


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # argparse prints usage and exits 2; keep it one line
        self.exit(EXIT_BAD_INPUT, f"swarm-mj: error: {message} (see --help)\n")


STEP_HELP = ("the control step: compiled (numba, the default), numpy (the readable reference, "
             "swarm_mj.law.paper), or deferred (compiled, with the weight update on a second thread "
             "beside the physics steps); the same law and the same numbers to rounding")


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="swarm-mj",
        description="Region-based shape control of a robot swarm with an adaptive RBF network "
        "(Lan et al. 2018), simulated in MuJoCo. SCENARIO is a YAML file or the name of a "
        f"shipped scenario in {SCENARIO_DIR.name}/ (see 'swarm-mj list').",
        epilog="Limits on what an input may ask for, each raised by its environment variable: "
        + ", ".join(f"{limit.env} ({limit.default} {limit.unit})" for limit in LIMITS.values()) + ".",
    )
    p.add_argument("--debug", action="store_true", help="show Python tracebacks on errors")
    p.add_argument("--version", action="version", version=_version(),
                   help="print swarm_mj's version and those of mujoco, rerun-sdk and numpy")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=_Parser)

    run = sub.add_parser("run", help="run a scenario, check its expectations, print a summary",
                         description="Run a scenario in MuJoCo, print a summary table of its "
                         "expectations and exit 1 if one fails or the run diverges.")
    run.add_argument("scenario", metavar="SCENARIO")
    run.add_argument("--dynamics", choices=["contact", "ideal"],
                     help="contact: robots and walls touch; ideal: contacts disabled (default: the "
                     "scenario's simulation.dynamics)")
    run.add_argument("--seed", type=_seed, help="seed of the initial state (default: the scenario's)")
    run.add_argument("--seeds", type=_seed_list, metavar="LIST",
                     help="run several seeds, e.g. 0-9 or 0,4,7, and print one row per seed")
    run.add_argument("--duration", type=_seconds, help="simulated seconds (default: the scenario's)")
    run.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="overrides",
                     help="override a scenario value, e.g. --set controller.network=false, or pick the law's "
                     "preset: --set controller.preset=paper_literal (shipped is the default) (repeatable)")
    run.add_argument("--controller", metavar="NAME|MODULE:CLASS", default=None,
                     help="the control law: paper (default), cheah2009, or package.module:Class "
                     "(a class with reset(n_robots, robot, dt) and step(sensed, dt) -> forces; see "
                     "swarm_mj/law/api.py)")
    run.add_argument("--summary", type=Path, metavar="FILE", help="write a JSON summary here")
    run.add_argument("--rrd", type=Path, metavar="FILE.rrd",
                     help="write a rerun recording (headless); open it later with 'rerun FILE.rrd'")
    run.add_argument("--record-every", type=_positive_int, default=1, metavar="K",
                     help="record every K-th control step in the .rrd (default: 1, every step)")
    run.add_argument("--figure", type=Path, metavar="FILE.png",
                     help="draw a paper-style figure (4 panels; needs the 'plot' extra)")
    run.add_argument("--panel-times", type=_float_list, metavar="T1,T2,..",
                     help="times of the figure's panels, s (default: the scenario's figure_times)")
    run.add_argument("--video", type=Path, metavar="FILE.mp4",
                     help="write a short top-down video (needs the 'video' extra)")
    run.add_argument("--video-view", choices=["follow", "world"], default="follow",
                     help="follow: centred on the reference point, robots at a readable size "
                     "(default); world: fixed bounds holding the whole run, walls still")
    run.add_argument("--save", type=Path, metavar="FILE.npz",
                     help="save the raw arrays (positions, velocities, region, metrics) for later figures")
    run.add_argument("--quiet", action="store_true", help="no progress on stderr")
    run.add_argument("--step", choices=STEPS, default="compiled", help=STEP_HELP)

    fig = sub.add_parser("figure", help="draw a paper-style figure from a saved run (--save)",
                         description="Redraw the four-panel figure from a run saved with --save.")
    fig.add_argument("saved", type=Path, metavar="RUN.npz")
    fig.add_argument("-o", "--output", type=Path, required=True, metavar="FILE.png")
    fig.add_argument("--panel-times", type=_float_list, metavar="T1,T2,..",
                     help="times of the panels, s (default: the scenario's figure_times, as run --figure "
                          "draws them; four evenly spaced where the file holds none)")

    model = sub.add_parser("model", help="write a scenario's generated MJCF model",
                           description="Write the MJCF that swarm_mj builds for a scenario.")
    model.add_argument("scenario", metavar="SCENARIO")
    model.add_argument("-o", "--output", type=Path, required=True, metavar="FILE.xml")

    val = sub.add_parser("validate", help="check scenario files without running them",
                         description="Load each scenario strictly and build its model.")
    val.add_argument("scenarios", nargs="+", metavar="SCENARIO")

    sub.add_parser("list", help="list the shipped scenarios", description="List shipped scenarios.")

    sub.add_parser("presets", help="the law's named presets and where they differ",
                   description="Print the paper law's presets (shipped, the default; paper_literal, "
                   "eq. 5-21 as written with the paper's gains) and every parameter where they differ. "
                   "Pick one with --set controller.preset=NAME or 'controller: {preset: NAME}' in a "
                   "scenario.")

    cmp = sub.add_parser("compare", help="contact-aware against idealised dynamics, seed by seed",
                         description="Run each seed in both dynamics from the same initial state, "
                         "controller and disturbance; print a table (mean ± spread over seeds and the "
                         "difference) and write table.csv, table.json, compare.rrd (first seed, both "
                         "runs side by side) and metrics.png into --out.")
    cmp.add_argument("scenario", metavar="SCENARIO")
    cmp.add_argument("--seeds", type=_seed_list, default=[0], metavar="LIST", help="e.g. 0-9 (default: 0)")
    cmp.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="overrides",
                     help="override a scenario value, e.g. --set controller.preset=paper_literal "
                     "(repeatable)")
    cmp.add_argument("--controller", metavar="NAME|MODULE:CLASS", default=None,
                     help="the law of a dynamics comparison (default: paper)")
    cmp.add_argument("--controllers", metavar="LIST", default=None,
                     help="instead: controller against controller, e.g. paper,cheah2009 (names or "
                     "package.module:Class), in each of --dynamics; writes table.csv and table.json")
    cmp.add_argument("--dynamics", default="contact,ideal", metavar="LIST",
                     help="with --controllers: contact, ideal or contact,ideal (default: both)")
    cmp.add_argument("--out", type=Path, default=Path("compare_out"), metavar="DIR",
                     help="output folder (default: compare_out)")
    cmp.add_argument("--record-every", type=_positive_int, default=1, metavar="K",
                     help="record every K-th control step in compare.rrd")
    cmp.add_argument("--quiet", action="store_true", help="no progress on stderr")
    cmp.add_argument("--step", choices=STEPS, default="compiled", help=STEP_HELP)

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
    sw.add_argument("--workers", type=_workers, default=os.cpu_count() or 1, metavar="N",
                    help=f"worker processes, 1 to {MAX_WORKERS} (default: the number of CPUs)")
    sw.add_argument("--ray", metavar="ADDRESS", nargs="?", const="local",
                    help="run as Ray tasks: on the cluster at ADDRESS (e.g. ray://head:10001 or "
                    "auto), or on a local Ray instance without an address (needs the 'ray' extra)")
    sw.add_argument("--out", type=Path, default=Path("sweep.csv"), metavar="FILE.csv")
    sw.add_argument("--summarize", type=Path, metavar="FILE.csv", help="summarize a sweep's CSV")
    sw.add_argument("--metric", default="inside_fraction", help="metric to summarize (final value)")
    sw.add_argument("--plot", type=Path, metavar="FILE.png", help="with --summarize: plot --metric")
    sw.add_argument("--plot-param", metavar="KEY", help="parameter on the plot's x axis")
    sw.add_argument("--quiet", action="store_true", help="no progress on stderr")
    sw.add_argument("--step", choices=STEPS, default="compiled", help=STEP_HELP)

    bench = sub.add_parser("bench", help="cost of the step loop over MuJoCo's bare mj_step",
                           description="Measure, per physics step and for each robot count, the bare "
                           "mj_step floor (timed in the loop, on a copy of its state, in CPU time), the "
                           "whole loop and its parts, and recording; print ratios to the floor and the "
                           "real-time factor, and write JSON with the machine and versions. The window "
                           "ends at the run's last physics step; what a run costs once at its end (the "
                           "last sample, the result, the checks) is reported apart, in ms per run.")
    bench.add_argument("--robots", type=_count_list, default=[100, 1000], metavar="LIST",
                       help="robot counts, e.g. 100,1000,10000 (default: 100,1000)")
    bench.add_argument("--seconds", type=_bench_seconds, default=2.0,
                       help="simulated seconds of the timed window (default 2.0: a run evaluates "
                            "coverage every 2 s, so the window holds it at a run's own rate; at most "
                            f"{MAX_BENCH_SECONDS:g})")
    bench.add_argument("--repeats", type=_repeats, default=3,
                       help=f"repeats per size, 1 to {MAX_REPEATS} (medians are reported)")
    bench.add_argument("--warmup", type=_bench_seconds, default=1.0,
                       help="simulated seconds run before the timed window, untimed (default 1.0: "
                            "past start-up and the robots' first second)")
    bench.add_argument("--packed", action="store_true",
                       help="a crowd in contact (1 to 2 contacts per robot: a hexagonal lattice 1 mm "
                            "closer than the robots' diameter, at rest, without the paper's f_i, its "
                            "robots outside yielding at every distance: controller.apf_yield_clearance "
                            "0) instead of the spread narrow-space start (no contacts)")
    bench.add_argument("--set", action="append", default=[], metavar="controller.KEY=VALUE",
                       dest="overrides",
                       help="replace one of the law's parameters (repeatable; the controller section's "
                            "keys, as in a scenario file), e.g. controller.rbf_width=9")
    bench.add_argument("--out", type=Path, default=Path("bench.json"), metavar="FILE.json")
    bench.add_argument("--solvers", action="store_true",
                       help="instead: physics cost of CG and Newton in a jammed crowd (400 robots, "
                            "about 120 contacts), frictionless and with friction 0.5")

    again = sub.add_parser("rerun-from", help="repeat a run from its --summary JSON and compare",
                           description="Repeat the run(s) a summary describes (scenario text, seed, "
                           "dynamics, duration, --set overrides) and check the final metrics match.")
    again.add_argument("summary_file", type=Path, metavar="SUMMARY.json")
    return p


def _version() -> str:
    from importlib import metadata

    from swarm_mj._version import __version__

    def installed(name: str) -> str:
        try:
            return metadata.version(name)
        except metadata.PackageNotFoundError:
            return "not installed"

    deps = ", ".join(f"{name} {installed(name)}" for name in ("mujoco", "rerun-sdk", "numpy"))
    return f"swarm-mj {__version__} ({deps})"


MAX_SEED = 2**63 - 1  # seeds are stored as int64 (npz, summaries)
MAX_WORKERS = 256
MAX_BENCH_SECONDS = 1000.0
MAX_REPEATS = 100
MAX_SIZES = 32  # robot counts in one bench


def _ranges(text: str, what: str, example: str) -> list[tuple[int, int]]:
    """``0-9,12`` -> [(0, 9), (12, 12)], without building the list (``0-999999999`` is cheap)."""
    ranges = []
    for part in text.split(","):
        m = re.fullmatch(r"\s*([0-9]{1,30})\s*(?:-\s*([0-9]{1,30})\s*)?", part)
        if not m:
            raise argparse.ArgumentTypeError(f"{clip(text, 60)!r} is not a {what} like {example}")
        lo = int(m[1])
        hi = int(m[2]) if m[2] is not None else lo
        if hi < lo:
            raise argparse.ArgumentTypeError(f"{clip(part.strip(), 60)!r}: the range runs backwards")
        ranges.append((lo, hi))
    return ranges


def _seed_list(text: str) -> list[int]:
    try:
        return _seeds(text)
    except InputError as err:  # a limit variable set wrong; argparse would hide the message
        raise argparse.ArgumentTypeError(str(err)) from None


def _seeds(text: str) -> list[int]:
    ranges = _ranges(text, "seed list", "0-9 or 1,3,5")
    if max(hi for _, hi in ranges) > MAX_SEED:
        raise argparse.ArgumentTypeError(f"{clip(text, 60)!r}: seeds must be in [0, 2**63 - 1]")
    total = sum(hi - lo + 1 for lo, hi in ranges)
    runs = LIMITS["runs"]
    if runs.exceeded(total):
        raise argparse.ArgumentTypeError(runs.refusal(f"{clip(text, 60)!r} names {total} seeds"))
    return [seed for lo, hi in ranges for seed in range(lo, hi + 1)]


def _count_list(text: str) -> list[int]:
    try:
        return _counts(text)
    except InputError as err:
        raise argparse.ArgumentTypeError(str(err)) from None


def _counts(text: str) -> list[int]:
    ranges = _ranges(text, "list of robot counts", "100,1000")
    if any(lo != hi for lo, hi in ranges):
        raise argparse.ArgumentTypeError(f"{clip(text, 60)!r}: give robot counts one by one, e.g. 100,1000")
    if len(ranges) > MAX_SIZES:
        raise argparse.ArgumentTypeError(f"{len(ranges)} robot counts; at most {MAX_SIZES}")
    robots = LIMITS["robots"]
    for n, _ in ranges:
        if n < 1:
            raise argparse.ArgumentTypeError(f"{n}: a robot count must be >= 1")
        if robots.exceeded(n):
            raise argparse.ArgumentTypeError(robots.refusal(f"{n} robots"))
    return [n for n, _ in ranges]


def _integer(text: str, lo: int, hi: int, what: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{clip(text, 40)!r} is not an integer") from None
    if not lo <= value <= hi:
        raise argparse.ArgumentTypeError(f"{clip(text, 40)} must be {what}")
    return value


def _seed(text: str) -> int:
    return _integer(text, 0, MAX_SEED, "an integer in [0, 2**63 - 1]")


def _positive_int(text: str) -> int:
    return _integer(text, 1, 2**31 - 1, ">= 1")


def _workers(text: str) -> int:
    return _integer(text, 1, MAX_WORKERS, f"in [1, {MAX_WORKERS}]")


def _repeats(text: str) -> int:
    return _integer(text, 1, MAX_REPEATS, f"in [1, {MAX_REPEATS}]")


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{clip(text, 40)!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{clip(text, 40)} must be a finite number")
    return value


def _seconds(text: str) -> float:
    value = _number(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"{clip(text, 40)} must be a positive number of seconds")
    return value


def _bench_seconds(text: str) -> float:
    value = _seconds(text)
    if value > MAX_BENCH_SECONDS:
        raise argparse.ArgumentTypeError(f"{clip(text, 40)} must be at most {MAX_BENCH_SECONDS:g} s")
    return value


def _float_list(text: str) -> list[float]:
    times = []
    for part in text.split(","):
        try:
            times.append(float(part))
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{clip(text, 60)!r} is not a list of seconds like 10,20,30") from None
    if any(not math.isfinite(t) or t < 0 for t in times):
        raise argparse.ArgumentTypeError(f"{clip(text, 60)!r}: times must be finite and >= 0 s")
    if len(times) > MAX_PANELS:
        raise argparse.ArgumentTypeError(f"{len(times)} times; a figure has at most {MAX_PANELS} panels")
    return times

"""Mutation testing of the pure core with mutmut 3, on the fast tests, one module at a time.

Usage::

    nice -n 10 python tools/mutation.py                      # all five core modules
    nice -n 10 python tools/mutation.py plant expectations   # some of them
    python tools/mutation.py controller --workers 2 --workdir /tmp/mut

Each module is mutated in a scratch copy of the repository (``--workdir``, default a folder under the
system's temporary directory), so the tree stays clean, and each runs only the test files that hold
it to a reference (``MODULES``): mutmut then runs, per mutant, those of them that call the mutated
function. Slow-marked tests never run. The script prints one line per module (killed / total and
the score) and the surviving mutants' names; ``mutmut show NAME`` in ``WORKDIR/MODULE`` shows one.
The README's "Testing" section explains every survivor. Exit code 0, or 1 if a module scores below
``--min-score``.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# module -> the test files that hold it to an independent reference (fast tests only)
MODULES: dict[str, list[str]] = {
    "plant": ["tests/plant/test_forces.py"],
    "expectations": ["tests/scenario/test_expectations.py", "tests/scenario/test_load.py"],
    "regions": ["tests/geometry/test_regions.py", "tests/test_properties.py", "tests/world/test_events.py"],
    "controller": ["tests/law/test_paper.py", "tests/test_properties.py", "tests/world/test_events.py"],
    "coverage": ["tests/metrics/test_coverage.py"],
}

MUTMUT_SECTION = """
[tool.mutmut]
source_paths = ["swarm_mj"]
only_mutate = ["swarm_mj/{module}.py"]
also_copy = ["scenarios"]
pytest_add_cli_args = ["-m", "not slow", "-p", "no:cacheprovider", "-q"]
pytest_add_cli_args_test_selection = {tests}
"""


def prepare(module: str, workdir: Path) -> Path:
    """A scratch copy of the package, its tests and a pyproject that mutates one module."""
    root = workdir / module
    if root.exists():
        shutil.rmtree(root)
    root.mkdir(parents=True)
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", ".hypothesis")
    shutil.copytree(ROOT / "swarm_mj", root / "swarm_mj", ignore=ignore)
    shutil.copytree(ROOT / "tests", root / "tests", ignore=ignore)
    shutil.copytree(ROOT / "scenarios", root / "scenarios")
    text = (ROOT / "pyproject.toml").read_text()
    text += MUTMUT_SECTION.format(module=module, tests=json.dumps(MODULES[module]))
    (root / "pyproject.toml").write_text(text)
    return root


def results(root: Path) -> dict[str, str]:
    """Mutant name -> status, from ``mutmut results --all true``."""
    out = subprocess.run([sys.executable, "-m", "mutmut", "results", "--all", "true"], cwd=root,
                         capture_output=True, text=True, env=_env(), check=True).stdout
    status = {}
    for line in out.splitlines():
        name, sep, state = line.strip().rpartition(": ")
        if sep and name.startswith("swarm_mj."):
            status[name] = state
    return status


def _env() -> dict[str, str]:
    # mutmut puts its mutated copy first on sys.path; a PYTHONPATH pointing at a checkout would
    # shadow it for any subprocess and is not needed
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env.setdefault("MPLBACKEND", "Agg")
    return env


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("modules", nargs="*", metavar="MODULE",
                    help=f"modules to mutate (default all: {', '.join(MODULES)})")
    ap.add_argument("--workers", type=int, default=2, help="parallel mutant runs (default 2)")
    ap.add_argument("--workdir", type=Path, default=Path(tempfile.gettempdir()) / "swarm_mj-mutation")
    ap.add_argument("--min-score", type=float, default=0.0, help="exit 1 below this score, percent")
    args = ap.parse_args(argv)
    unknown = [m for m in args.modules if m not in MODULES]
    if unknown:
        ap.error(f"{unknown[0]!r} is not a module; use one of {', '.join(MODULES)}")
    low = False
    for module in args.modules or list(MODULES):
        root = prepare(module, args.workdir)
        t0 = time.perf_counter()
        log = root / "mutmut-run.log"
        with open(log, "w") as fh:
            cmd = [sys.executable, "-m", "mutmut", "run", "--max-children", str(args.workers)]
            rc = subprocess.run(cmd, cwd=root, env=_env(), check=False, stdout=fh,
                                stderr=subprocess.STDOUT).returncode
        wall = time.perf_counter() - t0
        if rc != 0:
            print(f"{module}: mutmut failed (exit {rc}); the end of {log}:")
            print("\n".join(log.read_text().splitlines()[-15:]))
            return 2
        status = results(root)
        killed = sum(s in ("killed", "timeout", "segfault") for s in status.values())
        total = sum(s != "skipped" for s in status.values())
        score = 100.0 * killed / max(total, 1)
        low |= score < args.min_score
        print(f"{module}: {killed}/{total} killed, score {score:.1f}% ({wall:.0f} s), in {root}")
        for name, state in sorted(status.items()):
            if state not in ("killed", "timeout", "segfault"):
                print(f"  {state}: {name}")
    return 1 if low else 0


if __name__ == "__main__":
    sys.exit(main())

"""Pass rate and worst fill of narrow_space's geometry against reference speed and heading.

Usage::

    python benchmarks/speed_study.py --seeds 100-199 --out docs/speeds.png       # runs the sweeps
    python benchmarks/speed_study.py --csv-dir DIR --out docs/speeds.png          # plots DIR/x7.csv, ...

Sweeps each case of ``scenarios/speeds/`` (written by ``tools/speed_cases.py``) with
``swarm-mj sweep`` into ``--csv-dir`` (rows already there are kept, as the sweep resumes), then draws
two panels: the pass rate with its 95% Wilson interval, and the worst fill over the seeds (the least
``inside_fraction`` and the largest ``empty_circle`` at any of the case's fill checks), against the
reference speed, along x and along y. Prints the table the figure shows. Needs the 'plot' extra.
"""

from __future__ import annotations

import argparse
import csv
import math
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CASES = [("x", 1), ("x", 3), ("x", 5), ("x", 7), ("x", 8), ("y", 3), ("y", 5)]


def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """The 95% Wilson score interval of k successes in n."""
    if n == 0:
        return math.nan, math.nan
    p = k / n
    d = 1 + z * z / n
    c = p + z * z / (2 * n)
    r = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (c - r) / d, (c + r) / d


def summarize(path: Path) -> dict[str, float]:
    rows = list(csv.DictReader(path.open()))
    n = len(rows)
    passed = sum(r["passed"] == "True" for r in rows)
    diverged = sum(r["status"] == "diverged" for r in rows)

    def worst(prefix: str, pick: Callable[[list[float]], float]) -> float:
        values = [float(v) for r in rows for k, v in r.items()
                  if k.startswith(f"worst_{prefix}") and v not in ("", "nan")]
        return pick(values) if values else math.nan

    lo, hi = wilson(passed, n)
    return {"n": n, "passed": passed, "diverged": diverged, "lo": lo, "hi": hi,
            "inside": worst("inside_fraction_ge", min), "empty_circle": worst("empty_circle_le", max)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="100-199")
    ap.add_argument("--csv-dir", type=Path, default=Path("speed_study"))
    ap.add_argument("--out", type=Path, default=Path("speeds.png"))
    ap.add_argument("--no-run", action="store_true", help="only plot the CSVs already in --csv-dir")
    args = ap.parse_args()
    args.csv_dir.mkdir(parents=True, exist_ok=True)
    table = {}
    for axis, v in CASES:
        name = f"{axis}{v}"
        path = args.csv_dir / f"{name}.csv"
        if not args.no_run:
            scenario = ROOT / "scenarios" / "speeds" / f"{name}.yaml"
            subprocess.run([sys.executable, "-m", "swarm_mj", "sweep", str(scenario), "--seeds", args.seeds,
                            "--out", str(path), "--quiet"], check=True)
        if path.exists():
            table[(axis, v)] = summarize(path)
    print("case  seeds  passed  95% interval     diverged  worst inside_fraction  worst empty_circle")
    for (axis, v), s in table.items():
        print(f"{axis}{v:<4} {s['n']:5.0f}  {s['passed']:6.0f}  {100 * s['lo']:5.1f}-{100 * s['hi']:5.1f}%"
              f"  {s['diverged']:8.0f}  {s['inside']:21.3g}  {s['empty_circle']:18.4g}")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_rate, ax_fill) = plt.subplots(1, 2, figsize=(10, 4))
    for axis, marker, color in (("x", "o", "tab:blue"), ("y", "s", "tab:orange")):
        pts = [(v, s) for (a, v), s in table.items() if a == axis]
        if not pts:
            continue
        speeds = [v for v, _ in pts]
        rate = [100 * s["passed"] / s["n"] for _, s in pts]
        err = [[max(0.0, r - 100 * s["lo"]) for r, (_, s) in zip(rate, pts, strict=True)],
               [max(0.0, 100 * s["hi"] - r) for r, (_, s) in zip(rate, pts, strict=True)]]
        ax_rate.errorbar(speeds, rate, yerr=err, marker=marker, color=color, capsize=4, label=f"along {axis}")
        ax_fill.plot(speeds, [s["inside"] for _, s in pts], marker=marker, color=color,
                     label=f"least inside_fraction (≥ 0.95), along {axis}")
        ax_fill.plot(speeds, [s["empty_circle"] / 1.8 for _, s in pts], marker=marker, color=color, ls="--",
                     mfc="white", label=f"largest empty_circle / 1.8 (≤ 1), along {axis}")
    ax_rate.set(xlabel="reference speed (m/s)", ylabel="seeds passing every check (%)", ylim=(0, 105),
                title=f"pass rate, seeds {args.seeds} (95% interval)")
    ax_fill.axhline(0.95, color="grey", lw=0.8)
    ax_fill.axhline(1.0, color="grey", lw=0.8, ls="--")
    ax_fill.set(xlabel="reference speed (m/s)", title="worst over the seeds; grey: the checks' bounds")
    for ax in (ax_rate, ax_fill):
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()

"""The command line as a user drives it: a real process, real signals."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _start(*args: str) -> subprocess.Popen[str]:
    return subprocess.Popen([sys.executable, "-m", "swarm_mj", *args], cwd=ROOT, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_signal_stops_the_run_and_keeps_its_outputs(tmp_path, sig):
    rrd, summary = tmp_path / "run.rrd", tmp_path / "run.json"
    # 120 s of simulated time: the 31 s run ends in about 2 s, before its first progress line
    proc = _start("run", "narrow_space", "--duration", "120", "--rrd", str(rrd), "--summary", str(summary))
    deadline = time.monotonic() + 120
    assert proc.stderr is not None
    line = proc.stderr.readline()  # the first progress line: the step loop is running
    while "t=" not in line and time.monotonic() < deadline and line:
        line = proc.stderr.readline()
    assert "t=" in line, "no progress line before the deadline"
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 1, err
    assert "Traceback" not in err
    doc = json.loads(summary.read_text())
    assert doc["status"] == "interrupted" and not doc["passed"]
    assert 0 < doc["simulated_time"] < 120.0
    from rerun.chunk import RrdReader

    entities = {chunk.entity_path for store in RrdReader(rrd).recordings()
                for chunk in RrdReader(rrd).stream(store=store)}
    assert "/world/robots" in entities


def test_help_explains_every_command():
    out = subprocess.run([sys.executable, "-m", "swarm_mj", "run", "--help"], cwd=ROOT, text=True,
                         capture_output=True, check=True).stdout
    for flag in ("--dynamics", "--seed", "--seeds", "--duration", "--summary", "--rrd", "--figure",
                 "--video", "--save", "--set", "--quiet"):
        assert flag in out


def test_rerun_from_summary_repeats_the_run_exactly(tmp_path):
    from swarm_mj.cli.commands import main

    summary = tmp_path / "s.json"
    # 3 s is shorter than the smoke checks (exit 1), but the summary is complete and repeatable
    assert main(["run", "smoke", "--quiet", "--duration", "3", "--set", "controller.k_v=9",
                 "--summary", str(summary)]) == 1
    doc = json.loads(summary.read_text())
    assert doc["overrides"] == {"controller.k_v": "9"} and doc["duration"] == 3.0
    assert main(["rerun-from", str(summary)]) == 0
    doc["final_metrics"]["min_distance"] += 1e-3  # a tampered summary is not reproduced
    summary.write_text(json.dumps(doc))
    assert main(["rerun-from", str(summary)]) == 1


def test_version_names_the_package_and_its_engines(capsys):
    from importlib import metadata

    import swarm_mj
    from swarm_mj.cli.commands import main

    with pytest.raises(SystemExit) as exit_info:
        main(["--version"])
    assert exit_info.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith(f"swarm-mj {swarm_mj.__version__} (")
    assert f"mujoco {metadata.version('mujoco')}" in out


def test_shipped_scenarios_are_package_data_and_load_by_name():
    """The wheel carries swarm_mj/scenarios (pyproject package-data); it holds the top-level files."""
    import swarm_mj
    from swarm_mj import ScenarioError, load_scenario
    from swarm_mj.scenario.registry import SCENARIO_DIR

    package = Path(swarm_mj.__file__).resolve().parent
    assert SCENARIO_DIR.parent == package
    top = Path(__file__).resolve().parents[2] / "scenarios"
    shipped = {p.name: p.read_bytes() for p in SCENARIO_DIR.glob("*.yaml")}
    assert shipped == {p.name: p.read_bytes() for p in top.glob("*.yaml")}
    assert load_scenario("smoke").robots.count == 12
    with pytest.raises(ScenarioError, match="shipped: .*smoke"):
        load_scenario("no_such_scenario")


@pytest.mark.parametrize("command", [["run", "smoke", "--seeds", "0-199"],
                                     ["compare", "smoke", "--seeds", "0-199"]], ids=["run", "compare"])
def test_a_signal_stops_a_multi_seed_command_and_keeps_the_seeds_done(tmp_path, command):
    # Ctrl-C (or SIGTERM) must stop the whole command, not only the seed in progress, and what the
    # seeds before it gave is still printed and written.
    args = [*command, "--summary", str(tmp_path / "s.json")] if command[0] == "run" else [
        *command, "--out", str(tmp_path / "out")]
    proc = _start(*args)
    assert proc.stderr is not None
    deadline = time.monotonic() + 120
    seen = 0
    while seen < 2 and time.monotonic() < deadline:  # two seeds done
        line = proc.stderr.readline()
        if not line:
            break
        seen += line.lstrip().startswith("seed ")
    assert seen == 2, "no progress before the deadline"
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 1, err
    assert "Traceback" not in err and "interrupted" in err
    if command[0] == "run":
        assert (tmp_path / "s.json").exists(), out + err
        done = json.loads((tmp_path / "s.json").read_text())
        assert 2 <= len(done) < 200
        assert "seeds passed" in out
    else:
        assert (tmp_path / "out" / "table.json").exists(), out + err
        table = json.loads((tmp_path / "out" / "table.json").read_text())
        assert 2 <= len(table["seeds"]) < 200
        assert f"({len(table['seeds'])} seeds;" in out

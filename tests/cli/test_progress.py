"""Progress reports: a bar with rate and ETA on a terminal, the caller's plain lines elsewhere."""

from __future__ import annotations

import io

import pytest

from swarm_mj.cli.progress import Progress, format_bar


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_bar_shows_share_rate_and_eta():
    line = format_bar("run", 5.0, 20.0, 2.0, "sim s", "inside=0.50", width=10)
    # 5 of 20 sim s in 2 wall s: 2.5 sim s/s, 15 sim s left -> 6 s.
    assert line == "run [##........]  25% 5/20 sim s  2.5 sim s/s  ETA 6 s  inside=0.50"
    assert "ETA 1:40" in format_bar("sweep", 1, 11, 10.0, "runs")  # 10 runs left at 0.1 runs/s
    assert "ETA ?" in format_bar("run", 0.0, 20.0, 0.0, "sim s")  # no rate yet


def test_terminal_gets_one_redrawn_line_and_a_pipe_gets_plain_lines():
    tty = _Terminal()
    bar = Progress("run", 4, "seeds", stream=tty)
    for k in range(1, 5):
        bar.update(k, plain=f"seed {k} done", force=True)
    bar.close()
    out = tty.getvalue()
    assert out.count("\r") == 4 and out.endswith("\n") and out.count("\n") == 1
    assert "100% 4/4 seeds" in out and "seed 1 done" not in out

    pipe = io.StringIO()
    bar = Progress("run", 4, "seeds", stream=pipe)
    for k in range(1, 5):
        bar.update(k, plain=f"seed {k} done")
    bar.close()
    assert pipe.getvalue() == "".join(f"seed {k} done\n" for k in range(1, 5))


def test_run_result_repr_is_short(tmp_path):
    from swarm_mj import load_scenario
    from swarm_mj.run.loop import Simulation

    result = Simulation(load_scenario("smoke"), dynamics="ideal", duration=0.5).run()
    text = repr(result)
    assert len(text) < 300
    assert text.startswith("RunResult(scenario='smoke', seed=0, dynamics='ideal', status='completed'")
    assert f"samples={len(result.times)}" in text and "robots=12" in text


@pytest.mark.parametrize("quiet", [True, False])
def test_cli_progress_on_a_pipe_is_no_bar(quiet, capsys):
    from swarm_mj.cli.commands import main

    args = ["run", "smoke", "--dynamics", "ideal", "--duration", "1"] + (["--quiet"] if quiet else [])
    assert main(args) in (0, 1)
    err = capsys.readouterr().err
    assert "\r" not in err  # captured stderr is no terminal: never a bar
    if quiet:
        assert err == ""

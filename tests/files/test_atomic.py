"""Atomic writes: an interrupted write leaves the old file or nothing, never a partial or temporary file."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from swarm_mj.files.atomic import (
    TEMPORARY_PATTERN,
    atomic_path,
    is_temporary,
    output_problem,
    temporaries,
    temporary_sibling,
    write_text,
)

ROOT = Path(__file__).resolve().parents[2]


def test_the_temporary_name_is_hidden_beside_the_file_and_matches_the_pattern(tmp_path: Path) -> None:
    tmp = temporary_sibling(tmp_path / "run.mp4")
    assert tmp.parent == tmp_path and tmp.name.startswith(".run.mp4.") and tmp.name.endswith(".tmp")
    match = TEMPORARY_PATTERN.match(tmp.name)
    assert match is not None and match["name"] == "run.mp4" and int(match["pid"]) == os.getpid()
    assert not is_temporary(tmp_path / "run.mp4") and not is_temporary(tmp_path / ".run.mp4.tmp")


def test_an_exception_between_write_and_rename_keeps_the_old_file(tmp_path: Path) -> None:
    path = tmp_path / "out.json"
    path.write_text("old")
    with pytest.raises(RuntimeError, match="boom"), atomic_path(path) as tmp:
        tmp.write_text("new, half written")
        assert temporaries(tmp_path) == [tmp]  # the new content is only under the temporary name
        raise RuntimeError("boom")
    assert path.read_text() == "old"
    assert temporaries(tmp_path) == []


def test_an_exception_leaves_nothing_where_there_was_nothing(tmp_path: Path) -> None:
    path = tmp_path / "sub" / "out.json"
    with pytest.raises(KeyboardInterrupt), atomic_path(path) as tmp:
        tmp.write_text("partial")
        raise KeyboardInterrupt
    assert list(path.parent.iterdir()) == []


def _writer(path: Path) -> subprocess.Popen[str]:
    """A process that writes ``path`` through atomic_path and stops between the write and the rename."""
    code = textwrap.dedent(f"""
        import signal, sys, time
        from swarm_mj.files.atomic import atomic_path
        from swarm_mj.cli.commands import _sigterm
        signal.signal(signal.SIGTERM, _sigterm)  # as the CLI does: SIGTERM -> KeyboardInterrupt
        with atomic_path({str(path)!r}) as tmp:
            tmp.write_text("new, not yet renamed")
            print("written", flush=True)
            time.sleep(60)
    """)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.Popen([sys.executable, "-c", code], text=True, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, env=env)


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM, signal.SIGKILL],
                         ids=["SIGINT", "SIGTERM", "SIGKILL"])
def test_a_signal_between_write_and_rename_keeps_the_old_file(tmp_path: Path, sig: int) -> None:
    path = tmp_path / "summary.json"
    path.write_text("old")
    proc = _writer(path)
    assert proc.stdout is not None and proc.stdout.readline() == "written\n"
    assert len(temporaries(tmp_path)) == 1
    proc.send_signal(sig)
    proc.communicate(timeout=30)
    assert path.read_text() == "old"
    if sig != signal.SIGKILL:  # Python unwinds: the temporary file is removed at once
        assert temporaries(tmp_path) == []
    else:  # nothing runs in a killed process; a later write to the path removes what it left
        (left,) = temporaries(tmp_path)
        write_text(path, "newer")  # too fresh to be called stale (a writer elsewhere may own it)
        assert temporaries(tmp_path) == [left]
        hour_ago = time.time() - 3600
        os.utime(left, (hour_ago, hour_ago))
        write_text(path, "newest")
        assert path.read_text() == "newest"
        assert temporaries(tmp_path) == []


def test_a_live_writers_temporary_file_is_not_removed(tmp_path: Path) -> None:
    path = tmp_path / "a.txt"
    proc = _writer(path)
    try:
        assert proc.stdout is not None and proc.stdout.readline() == "written\n"
        (theirs,) = temporaries(tmp_path)
        hour_ago = time.time() - 3600
        os.utime(theirs, (hour_ago, hour_ago))
        write_text(path, "mine")
        assert temporaries(tmp_path) == [theirs]  # old, but its writer is alive: left alone
    finally:
        proc.kill()
        proc.communicate(timeout=30)


def test_output_problems(tmp_path: Path) -> None:
    (tmp_path / "folder").mkdir()
    (tmp_path / "file").write_text("x")
    assert output_problem(tmp_path / "new" / "deeper" / "out.json") is None
    assert output_problem(tmp_path / "file") is None  # replaced
    assert output_problem(tmp_path / "folder") == "is a directory"
    assert output_problem(tmp_path / "file" / "out.json") == f"{tmp_path / 'file'} is not a directory"
    assert output_problem(tmp_path / "file", directory=True) == "exists and is not a directory"
    assert output_problem(tmp_path / "folder", directory=True) is None
    assert "not a regular file" in (output_problem(Path(os.devnull)) or "")
    assert temporaries(tmp_path) == [] and sorted(p.name for p in tmp_path.iterdir()) == ["file", "folder"]


WRITERS = ["npz", "rrd", "comparison rrd", "summary json", "bench json", "model xml", "sweep csv",
           "figure png", "video mp4"]


@pytest.fixture(scope="module")
def writers() -> dict[str, object]:
    """Every writer of the package, each given the final path; all must go through a temporary sibling."""
    from fixture_texts import ring_run

    from swarm_mj import parse_scenario
    from swarm_mj.cli.commands import _write_json
    from swarm_mj.outputs.arrays import save_run
    from swarm_mj.outputs.figure import draw_figure
    from swarm_mj.outputs.record import write_comparison_rrd, write_rrd
    from swarm_mj.run.loop import Simulation
    from swarm_mj.studies.bench import write_bench
    from swarm_mj.studies.sweep import _rewrite
    from swarm_mj.world.model import write_model

    scenario = parse_scenario(ring_run("atomic_test", duration=0.3, hole=False), "t.yaml")
    result = Simulation(scenario, dynamics="ideal").run()
    writers = {
        "npz": lambda p: save_run(result, p),
        "rrd": lambda p: write_rrd(result, p),
        "comparison rrd": lambda p: write_comparison_rrd({"a": result, "b": result}, p),
        "summary json": lambda p: _write_json(p, result.summary()),
        "bench json": lambda p: write_bench({"sizes": []}, p),
        "model xml": lambda p: write_model(scenario, p),
        "sweep csv": lambda p: _rewrite(p, ["scenario", "seed"], [["x", "0"]]),
    }
    from swarm_mj.outputs.video import write_video

    writers["figure png"] = lambda p: draw_figure(result, p)
    writers["video mp4"] = lambda p: write_video(result, p)
    return writers


@pytest.mark.parametrize("kind", list(WRITERS))
def test_every_writer_goes_through_a_temporary_name(kind: str, writers: dict[str, object], tmp_path: Path,
                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    """Fail each writer between its write and its rename: the final path must still hold the old
    file, the new content must have been whole under a temporary name, and that name must be gone."""
    if kind == "figure png":
        pytest.importorskip("matplotlib")
    if kind == "video mp4":
        pytest.importorskip("imageio_ffmpeg")
    path = tmp_path / f"out.{kind.split()[-1]}"
    path.write_bytes(b"old")
    renames: list[tuple[Path, int]] = []
    real_replace = os.replace

    def failing_replace(src: str | Path, dst: str | Path) -> None:
        if Path(dst) != path:  # not this output (e.g. a cache entry)
            real_replace(src, dst)
            return
        renames.append((Path(src), Path(src).stat().st_size))
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", failing_replace)
    with pytest.raises(OSError, match="No space left on device"):
        writers[kind](path)  # type: ignore[operator]
    assert len(renames) == 1, "the output was not renamed onto its final name"
    (src, size), = renames
    assert is_temporary(src) and src.parent == tmp_path and size > 0
    assert path.read_bytes() == b"old"
    assert temporaries(tmp_path) == []
    monkeypatch.setattr(os, "replace", real_replace)
    writers[kind](path)  # type: ignore[operator]
    assert path.read_bytes() != b"old" and temporaries(tmp_path) == []

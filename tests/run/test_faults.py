"""Faults a user meets: a full disk, a read-only folder, a bad output path, a killed sweep.

Each must end in one line naming the output and the reason, keep every other output, and leave no
partial and no temporary file. The full-disk tests mount a small tmpfs (root and CAP_SYS_ADMIN); where
mounting is not allowed they are skipped with a message. A read-only folder is a read-only tmpfs for
root (who writes through permission bits) and a mode-555 folder for anyone else.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from swarm_mj.cli.commands import main
from swarm_mj.files.atomic import temporaries

ROOT = Path(__file__).resolve().parents[2]

SMALL = """
name: small
robots: {count: 4, radius: 0.2}
initial: {size: [8.0, 8.0], speed_max: 0.5, min_separation: 1.5}
reference: {velocity: [1.0, 0.0]}
regions: [{start: 0.0, shape: circle, radius: 3.0}]
simulation: {duration: 0.5, dynamics: ideal}
expect: ["min_distance > 0.4 always"]
"""


def _mount(where: Path, options: str) -> None:
    where.mkdir(parents=True, exist_ok=True)
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(where)],
                          capture_output=True, text=True, check=False)
    if done.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({done.stderr.strip() or done.returncode}); this "
                    "fault test needs root with CAP_SYS_ADMIN")


def _unmount(where: Path) -> None:
    subprocess.run(["umount", "-l", str(where)], capture_output=True, check=False)


def _fill(disk: Path, leave: int = 0) -> Path:
    """Fill the tmpfs at ``disk``, then give back ``leave`` bytes (whole pages)."""
    filler = disk / "filler"
    fd = os.open(filler, os.O_WRONLY | os.O_CREAT, 0o600)
    try:
        block = b"\0" * 4096
        with contextlib.suppress(OSError):
            while True:
                os.write(fd, block)
        size = os.fstat(fd).st_size
        os.ftruncate(fd, max(size - leave, 0))
    finally:
        os.close(fd)
    return filler


@pytest.fixture
def full_disk(tmp_path: Path) -> Iterator[Path]:
    """A 64 kB tmpfs with no free byte left."""
    disk = tmp_path / "disk"
    _mount(disk, "size=64k")
    try:
        _fill(disk)
        yield disk
    finally:
        _unmount(disk)


@pytest.fixture
def read_only_dir(tmp_path: Path) -> Iterator[Path]:
    where = tmp_path / "ro"
    if os.geteuid() != 0:
        where.mkdir()
        where.chmod(0o555)
        yield where
        where.chmod(0o755)
        return
    _mount(where, "ro,size=16k")
    try:
        yield where
    finally:
        _unmount(where)


@pytest.fixture
def small(tmp_path: Path) -> Path:
    path = tmp_path / "small.yaml"
    path.write_text(SMALL)
    return path


@pytest.fixture(scope="module")
def saved_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("saved")
    (folder / "small.yaml").write_text(SMALL)
    path = folder / "saved.npz"
    assert main(["run", str(folder / "small.yaml"), "--quiet", "--save", str(path)]) == 0
    return path


def _no_simulation(monkeypatch: pytest.MonkeyPatch) -> None:
    """Make any simulation (run, bench, compare) or sweep fail the test: the refusal must come first."""
    from swarm_mj.run import loop as sim
    from swarm_mj.studies import sweep

    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError("a simulation started before the output path was checked")

    monkeypatch.setattr(sim.Simulation, "__init__", refuse)
    monkeypatch.setattr(sweep, "sweep", refuse)


# (command line before the output, flag, file name, whether the output is a folder)
OUTPUTS = [
    (["run", "{small}", "--summary"], "--summary", "s.json", False),
    (["run", "{small}", "--rrd"], "--rrd", "r.rrd", False),
    (["run", "{small}", "--save"], "--save", "a.npz", False),
    (["run", "{small}", "--figure"], "--figure", "f.png", False),
    (["run", "{small}", "--video"], "--video", "v.mp4", False),
    (["model", "{small}", "-o"], "-o", "m.xml", False),
    (["figure", "{saved}", "-o"], "-o", "f.png", False),
    (["bench", "--robots", "4", "--seconds", "0.1", "--repeats", "1", "--out"], "--out", "b.json", False),
    (["sweep", "{small}", "--seeds", "0", "--dynamics", "ideal", "--workers", "1", "--out"], "--out",
     "s.csv", False),
    (["compare", "{small}", "--out"], "--out", "cmp", True),
]


@pytest.mark.parametrize("problem", ["read-only folder", "folder as the file", "under a regular file"])
@pytest.mark.parametrize(("before", "flag", "name", "folder"), OUTPUTS,
                         ids=[f"{o[0][0]} {o[1]}" for o in OUTPUTS])
def test_a_bad_output_path_is_refused_before_the_run(
    problem: str, before: list[str], flag: str, name: str, folder: bool, tmp_path: Path, small: Path,
    saved_run: Path, request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    if problem == "read-only folder":
        target = request.getfixturevalue("read_only_dir") / name
        reason = "cannot write in"
    elif problem == "folder as the file":
        target = tmp_path / "a_folder"
        target.mkdir()
        if folder:  # a folder is what the flag wants: give it a regular file instead
            target = tmp_path / "a_file"
            target.write_text("x")
        reason = "exists and is not a directory" if folder else "is a directory"
    else:
        (tmp_path / "plain").write_text("x")
        target = tmp_path / "plain" / name
        reason = "is not a directory"
    argv = [a.format(small=small, saved=saved_run) for a in before] + [str(target)]
    _no_simulation(monkeypatch)
    capsys.readouterr()
    assert main(argv) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert err.count("\n") == 1 and err.startswith(f"swarm-mj: error: {flag} {target}: "), err
    assert reason in err, err
    assert temporaries(tmp_path) == []


RUN_OUTPUTS = {"--summary": "s.json", "--rrd": "r.rrd", "--save": "a.npz", "--figure": "f.png",
               "--video": "v.mp4"}


@pytest.mark.parametrize("flag", list(RUN_OUTPUTS))
def test_a_full_disk_loses_one_output_and_keeps_the_others(
    flag: str, full_disk: Path, tmp_path: Path, small: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    pytest.importorskip("matplotlib")
    pytest.importorskip("imageio_ffmpeg")
    ok = tmp_path / "ok"
    paths = {f: (full_disk if f == flag else ok) / name for f, name in RUN_OUTPUTS.items()}
    argv = ["run", str(small), "--quiet", *(x for f, p in paths.items() for x in (f, str(p)))]
    capsys.readouterr()
    assert main(argv) == 1
    out, err = capsys.readouterr()
    assert err == (f"swarm-mj: error: {flag} {paths[flag]}: not written (No space left on device); "
                   "the other outputs are kept\n")
    assert "PASSED" in out  # the run itself passed; the exit code says an output is missing
    assert not paths[flag].exists()
    assert temporaries(full_disk) == [] and temporaries(ok) == []
    for f, path in paths.items():
        if f == flag:
            continue
        assert path.stat().st_size > 0, f
    if flag != "--summary":
        assert json.loads(paths["--summary"].read_text())["status"] == "completed"
    if flag != "--save":
        from swarm_mj.outputs.arrays import load_run

        assert load_run(paths["--save"]).positions.shape[1] == 4
    if flag != "--rrd":
        from rerun.chunk import RrdReader

        assert RrdReader(paths["--rrd"]).recordings()
    if flag != "--figure":
        assert paths["--figure"].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_full_disk_fails_model_bench_and_compare_outputs_in_one_line_each(
    full_disk: Path, small: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    from swarm_mj.studies import bench

    capsys.readouterr()
    assert main(["model", str(small), "-o", str(full_disk / "m.xml")]) == 1
    err = capsys.readouterr().err
    assert err == f"swarm-mj: error: -o {full_disk / 'm.xml'}: not written (No space left on device)\n"
    monkeypatch.setattr(bench, "run_bench", lambda *args, **kwargs: {"sizes": [], "machine": {}})
    assert main(["bench", "--robots", "4", "--out", str(full_disk / "b.json")]) == 1
    err = capsys.readouterr().err
    assert err == f"swarm-mj: error: --out {full_disk / 'b.json'}: not written (No space left on device)\n"
    assert main(["compare", str(small), "--quiet", "--out", str(full_disk / "cmp")]) == 1
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 4, err  # table.csv, table.json, compare.rrd, metrics.png: each one line
    assert all(line.startswith(f"swarm-mj: error: --out {full_disk / 'cmp'}: ") and
               line.endswith("not written (No space left on device)") for line in err), err
    assert sorted(p.name for p in full_disk.iterdir()) == ["cmp", "filler"]
    assert list((full_disk / "cmp").iterdir()) == []


def _rows(path: Path) -> list[str]:
    return path.read_text().splitlines()[1:]


def test_a_full_disk_mid_sweep_keeps_whole_rows_and_resumes(tmp_path: Path) -> None:
    """A page for the header and two rows: the third row fails, is cut back off, and the sweep stops
    with an OSError; once there is room the same sweep runs only what is missing."""
    from swarm_mj.studies.sweep import load_sweep, read_table, sweep

    disk = tmp_path / "disk"
    _mount(disk, "size=64k")
    try:
        filler = _fill(disk, leave=4096)
        out = disk / "s.csv"
        long_text = "'" + "a long description " * 70 + "'"  # about 1.4 kB in each row
        grid = {"description": [long_text]}
        with pytest.raises(OSError, match="No space left on device"):
            sweep(SMALL, "s.yaml", grid, range(6), ["ideal"], out, workers=1)
        table = read_table(out)
        assert table is not None and table.cut is None and table.bad == []
        assert 1 <= len(table.rows) < 6
        assert out.read_bytes().endswith(b"\n") and temporaries(disk) == []
        kept = _rows(out)
        filler.unlink()
        done, failed, skipped = sweep(SMALL, "s.yaml", grid, range(6), ["ideal"], out, workers=1)
        assert (done + skipped, failed, skipped) == (6, 0, len(kept))
        records = load_sweep(out)
        assert [r["seed"] for r in records] == list(range(6))  # one row per run, sorted
        assert set(kept) <= set(_rows(out))  # no row written before the fault was lost
        assert temporaries(disk) == []
    finally:
        _unmount(disk)


def _children(pid: int) -> list[int]:
    kids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        with contextlib.suppress(OSError, ValueError, IndexError):
            fields = stat.read_text().rsplit(")", 1)[1].split()
            if int(fields[1]) == pid:
                kids.append(int(stat.parent.name))
    return kids


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"  # a zombie has exited; only its parent's wait is missing


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads processes from /proc (Linux)")
def test_sigkill_of_the_sweeps_parent_stops_its_workers_and_loses_no_row(tmp_path: Path) -> None:
    from swarm_mj.studies.sweep import load_sweep, read_table, sweep

    text = SMALL.replace("duration: 0.5", "duration: 10.0")  # about 1-2 s of wall time per run
    scenario, out = tmp_path / "long.yaml", tmp_path / "s.csv"
    scenario.write_text(text)
    proc = subprocess.Popen(
        [sys.executable, "-m", "swarm_mj", "sweep", str(scenario), "--seeds", "0-3", "--dynamics", "ideal",
         "--workers", "2", "--out", str(out), "--quiet"],
        cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)}, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and len(_rows(out) if out.exists() else []) < 1:
            time.sleep(0.05)  # the first row: the other runs are then under way in both workers
        workers = _children(proc.pid)
        assert len(workers) == 2 and all(_alive(w) for w in workers), workers
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
        kept = _rows(out)
        assert 1 <= len(kept) < 4
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and any(_alive(w) for w in workers):
            time.sleep(0.05)
        assert not any(_alive(w) for w in workers), "workers outlived their sweep"
    finally:
        proc.kill()
        proc.communicate(timeout=10)
    table = read_table(out)
    assert table is not None and table.bad == [] and table.cut is None and len(table.rows) == len(kept)
    done, failed, skipped = sweep(text, str(scenario), {}, range(4), ["ideal"], out, workers=2)
    assert (done, failed, skipped) == (4 - len(kept), 0, len(kept))
    assert [r["seed"] for r in load_sweep(out)] == [0, 1, 2, 3]
    assert set(kept) <= set(_rows(out))
    assert temporaries(tmp_path) == []


@pytest.mark.parametrize("leave", [0, 16384, 49152], ids=["full", "16 kB free", "48 kB free"])
def test_a_recording_that_runs_out_of_room_is_one_oserror_and_no_file(
    tmp_path: Path, leave: int, capfd: pytest.CaptureFixture[str]
) -> None:
    """Out of room at the start (the sink cannot open) or part-way (the writer thread fails)."""
    from fixture_texts import ring_run

    from swarm_mj import parse_scenario
    from swarm_mj.outputs.record import write_rrd
    from swarm_mj.run.loop import Simulation

    result = Simulation(parse_scenario(ring_run("full_rrd", duration=1.0, hole=False), "t.yaml")).run()
    disk = tmp_path / "disk"
    _mount(disk, "size=64k")
    try:
        _fill(disk, leave=leave)
        capfd.readouterr()
        with pytest.raises(OSError, match="No space left on device"):
            write_rrd(result, disk / "r.rrd")
        assert capfd.readouterr().err == ""  # rerun's own log lines were gathered into the error
        assert sorted(p.name for p in disk.iterdir()) == ["filler"]
    finally:
        _unmount(disk)


def test_two_flags_naming_one_file_are_refused(tmp_path: Path, small: Path, monkeypatch: pytest.MonkeyPatch,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    _no_simulation(monkeypatch)
    same = tmp_path / "out.bin"
    assert main(["run", str(small), "--summary", str(same), "--save", str(same)]) == 2
    assert capsys.readouterr().err == (f"swarm-mj: error: --save {same}: the same file as --summary; "
                                       "give each output its own\n")

"""Writing outputs so that a failure leaves the old file or nothing: never a partial file, never a
temporary one.

Every output of swarm_mj (``.rrd``, ``.npz``, summary JSON, figure PNG, video MP4, model XML, CSV
rewrites, the model cache) goes through :func:`atomic_path`: it is written under a hidden sibling
name matching :data:`TEMPORARY_PATTERN` (``.<name>.<pid>.<8 hex>.tmp``) and renamed onto its final
name once complete. The rename is atomic on POSIX file systems, so a reader sees the old file or the
whole new one. An exception or a signal that Python turns into one (Ctrl-C; SIGTERM in the CLI)
removes the temporary file; one left by a process that was killed outright (SIGKILL, a power cut) is
removed by the next write to the same path once its process is gone and the file is a minute old.

:func:`output_problem` checks before a run that a path can be written, so that a bad path is refused
before any simulation rather than after it.
"""

from __future__ import annotations

import contextlib
import errno
import glob
import os
import re
import sys
import threading
import time
import uuid
from collections.abc import Iterator
from pathlib import Path

# The one temporary name: hidden, then the final name, the writer's pid and 8 random hex digits.
TEMPORARY_PATTERN = re.compile(r"^\.(?P<name>.+)\.(?P<pid>[0-9]+)\.[0-9a-f]{8}\.tmp$")
STALE_SECONDS = 60.0  # s unchanged after which a dead writer's temporary file is removed
_PROBE_NAME = "swarm_mj-probe"  # the file output_problem creates and removes to test a folder


def temporary_sibling(path: Path) -> Path:
    """A fresh hidden name in ``path``'s folder, to write to before an atomic rename onto ``path``."""
    return path.with_name(f".{path.name}.{os.getpid()}.{uuid.uuid4().hex[:8]}.tmp")


def is_temporary(path: Path) -> bool:
    """Whether ``path`` is named like a :func:`temporary_sibling`."""
    return TEMPORARY_PATTERN.match(path.name) is not None


def temporaries(folder: Path) -> list[Path]:
    """The temporary files (named by :func:`temporary_sibling`) in ``folder``, recursively."""
    return sorted(p for p in Path(folder).rglob(".*.tmp") if is_temporary(p))


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True  # someone else's process
    return True


def remove_stale_temporaries(path: Path, now: float | None = None) -> None:
    """Remove the temporary siblings of ``path`` left by a writer that is gone.

    A sibling is stale when no process has its pid here and it has not changed for
    :data:`STALE_SECONDS` (the age guards a writer on another machine sharing the folder, whose pid
    means nothing here).
    """
    now = time.time() if now is None else now
    for name in glob.glob(glob.escape(str(path.parent / f".{path.name}.")) + "*.tmp"):
        match = TEMPORARY_PATTERN.match(Path(name).name)
        if match is None or match["name"] != path.name or _alive(int(match["pid"])):
            continue
        with contextlib.suppress(OSError):
            if now - os.stat(name).st_mtime > STALE_SECONDS:
                os.unlink(name)


@contextlib.contextmanager
def atomic_path(path: str | Path, fsync: bool = True) -> Iterator[Path]:
    """Yield a temporary path to write ``path``'s new content to; rename it onto ``path`` on success.

    On any exception (KeyboardInterrupt included) the temporary file is removed and ``path`` is left
    as it was. The folder is created if missing.

    Args:
        path: The final path.
        fsync: Flush the new content to the disk before the rename, so that a power cut after the
            rename cannot leave an empty file under the final name.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(path)
    tmp = temporary_sibling(path)
    try:
        yield tmp
        if fsync and tmp.is_file():
            fd = os.open(tmp, os.O_RDONLY)
            try:
                os.fsync(fd)
            finally:
                os.close(fd)
        os.replace(tmp, path)
    finally:
        with contextlib.suppress(OSError):
            tmp.unlink()  # a no-op after the rename


def write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically."""
    path = Path(path)
    with atomic_path(path) as tmp, open(tmp, "xb") as fh:
        fh.write(data)
    return path


def write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    return write_bytes(path, text.encode())


class OutputsNotWritten(Exception):
    """Some of several outputs could not be written; the others were.

    Attributes:
        failed: (path, reason) of each output not written.
        written: The outputs written.
    """

    def __init__(self, failed: list[tuple[Path, str]], written: list[Path]) -> None:
        super().__init__("; ".join(f"{path}: {why}" for path, why in failed))
        self.failed = failed
        self.written = written


class CapturedText:
    """What :func:`captured_stderr` collected; ``text`` is complete once the ``with`` block has ended."""

    def __init__(self) -> None:
        self.text = ""


@contextlib.contextmanager
def captured_stderr() -> Iterator[CapturedText]:
    """Collect what is written to file descriptor 2 inside the block, by native code and child
    processes too, instead of letting it reach the terminal.

    rerun's file sink and ffmpeg report a failed write (a full disk) as several lines of their own
    log on fd 2; collecting them lets the caller report one line with the reason, and pass the text
    on when nothing failed. If the block raises, the text is passed on to stderr as it was.
    """
    captured = CapturedText()
    sys.stderr.flush()
    saved = os.dup(2)
    read_end, write_end = os.pipe()
    chunks: list[bytes] = []

    def drain() -> None:
        with contextlib.suppress(OSError):  # the read end closed under a stuck writer
            while data := os.read(read_end, 65536):
                chunks.append(data)

    thread = threading.Thread(target=drain, name="swarm_mj-stderr", daemon=True)
    thread.start()
    os.dup2(write_end, 2)
    os.close(write_end)
    failed = True
    try:
        yield captured
        failed = False
    finally:
        sys.stderr.flush()
        os.dup2(saved, 2)  # closes the pipe's last write end (children that held it have exited)
        os.close(saved)
        thread.join(timeout=10)
        os.close(read_end)
        captured.text = b"".join(chunks).decode(errors="replace")
        if failed and captured.text:
            sys.stderr.write(captured.text)


_OS_ERROR = re.compile(r"os error (\d+)|\[Errno (\d+)\]")


def os_error_in(text: str) -> OSError | None:
    """The first OS error a native log names (``(os error 28)``, ``[Errno 28]``), as an OSError."""
    match = _OS_ERROR.search(text)
    if match is None:
        if "No space left on device" in text:
            return OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return None
    number = int(match[1] or match[2])
    return OSError(number, os.strerror(number))


def reason(err: BaseException) -> str:
    """A short reason for a failed write: the OS's words (``No space left on device``) if it gave any."""
    if isinstance(err, OSError) and err.strerror:
        return err.strerror
    text = str(err).strip().splitlines()
    return text[0] if text else type(err).__name__


def output_problem(path: Path, directory: bool = False, exists_ok: bool = True) -> str | None:
    """Why ``path`` cannot be written, or None if it can. Creates nothing (a probe file is removed).

    Args:
        path: The output file (or, with ``directory``, folder).
        directory: ``path`` is a folder that will hold several outputs.
        exists_ok: An existing file may be replaced (False: its existence is the problem).
    """
    path = Path(path)
    if path.exists() or path.is_symlink():
        if directory and not path.is_dir():
            return "exists and is not a directory"
        if not directory and path.is_dir():
            return "is a directory"
        if not directory and not path.is_file():
            return "exists and is not a regular file (a device, FIFO or socket is not replaced)"
        if not exists_ok and not directory:
            return "exists"
    folder = path if directory and path.is_dir() else path.parent
    while not folder.exists():  # the nearest existing ancestor: the missing folders are created there
        folder = folder.parent
    if not folder.is_dir():
        return f"{folder} is not a directory"
    probe = temporary_sibling(folder / _PROBE_NAME)
    try:
        fd = os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except OSError as err:
        if err.errno == errno.ENOSPC:
            return f"no space left on the device of {folder}"
        return f"cannot write in {folder} ({reason(err)})"
    os.close(fd)
    with contextlib.suppress(OSError):
        os.unlink(probe)
    return None

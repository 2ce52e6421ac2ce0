"""Progress on stderr: a bar with rate and ETA on a terminal, plain lines for pipes and CI.

:class:`Progress` decides once, from ``stream.isatty()``: on a terminal it redraws one line in place
(``\\r``), at most every :data:`REDRAW_SECONDS`; elsewhere it writes the caller's plain line for
each update, as logs want. Pure python; the CLI owns when to report.
"""

from __future__ import annotations

import sys
import time
from typing import TextIO

REDRAW_SECONDS = 0.1  # s between redraws of the bar
BAR_WIDTH = 28  # characters


def _duration(seconds: float) -> str:
    if seconds != seconds or seconds == float("inf"):  # NaN or no rate yet
        return "?"
    seconds = max(0.0, seconds)
    if seconds < 60:
        return f"{seconds:.0f} s"
    minutes, secs = divmod(int(round(seconds)), 60)
    if minutes < 60:
        return f"{minutes}:{secs:02d}"
    hours, minutes = divmod(minutes, 60)
    return f"{hours}:{minutes:02d}:{secs:02d}"


def format_bar(label: str, done: float, total: float, elapsed: float, unit: str, note: str = "",
               width: int = BAR_WIDTH) -> str:
    """One line: label, bar, percent, done/total, rate (``unit`` per wall second) and ETA.

    Args:
        label: What is running.
        done: Work done so far, in ``unit``.
        total: All the work, in ``unit`` (> 0).
        elapsed: Wall seconds since the start.
        unit: Unit of ``done`` and ``total`` (``s`` of simulated time, ``runs``, ``seeds``).
        note: Appended after the ETA (latest values, say).
        width: Characters of the bar.
    """
    share = min(max(done / total, 0.0), 1.0) if total > 0 else 0.0
    filled = int(share * width)
    rate = done / elapsed if elapsed > 0 else float("nan")
    eta = (total - done) / rate if rate > 0 else float("nan")
    rate_text = f"{rate:.3g} {unit}/s" if rate == rate else f"? {unit}/s"
    line = (f"{label} [{'#' * filled}{'.' * (width - filled)}] {100 * share:3.0f}% "
            f"{done:g}/{total:g} {unit}  {rate_text}  ETA {_duration(eta)}")
    return f"{line}  {note}" if note else line


class Progress:
    """A progress report for ``total`` units of work on ``stream`` (stderr by default).

    Args:
        label: What is running.
        total: All the work, in ``unit``.
        unit: Unit of the work.
        stream: Where to write; a bar if it is a terminal, plain lines otherwise.
    """

    def __init__(self, label: str, total: float, unit: str, stream: TextIO | None = None) -> None:
        self.label, self.total, self.unit = label, total, unit
        self.stream = stream if stream is not None else sys.stderr
        isatty = getattr(self.stream, "isatty", None)
        self.bar = bool(isatty and isatty())
        self.started = time.perf_counter()
        self._drawn = 0.0
        self._width = 0

    def update(self, done: float, note: str = "", plain: str | None = None, force: bool = False) -> None:
        """Report ``done`` units: redraw the bar, or write ``plain`` (if given) as one line."""
        now = time.perf_counter()
        if not self.bar:
            if plain is not None:
                self.stream.write(plain + "\n")
                self.stream.flush()
            return
        if not force and now - self._drawn < REDRAW_SECONDS and done < self.total:
            return
        self._drawn = now
        line = format_bar(self.label, done, self.total, now - self.started, self.unit, note)
        self.stream.write("\r" + line + " " * max(0, self._width - len(line)))  # clear a longer last line
        self.stream.flush()
        self._width = len(line)

    def close(self) -> None:
        """End the bar's line (plain lines need nothing)."""
        if self.bar and self._width:
            self.stream.write("\n")
            self.stream.flush()
            self._width = 0

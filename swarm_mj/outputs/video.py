"""A short top-down video of a run, headless.

Frames are drawn directly with numpy (discs, boxes, boundary dots, a metre grid and a small bitmap
font into an RGB array), which is 10-100x faster than rendering the MuJoCo scene offscreen (see
NOTES), and encoded with the ffmpeg binary that the optional ``imageio-ffmpeg`` package ships in its
wheel (``pip install 'swarm_mj[video]'``).

Each frame carries a grid in world metres labelled along its left and bottom edges, a scale bar
and the simulated time. Two views (:data:`View`):

- ``follow`` (default): a square view centred on the reference point p_r with a fixed span, so the
  robots keep their size on screen; the grid and the walls move past, as the world does relative
  to the formation. It reads best for a swarm that travels far (narrow_space: 155 m), where a
  fixed view would draw each robot a pixel or two wide.
- ``world``: fixed bounds holding every robot, region boundary and wall of the whole run (the
  shape of the frame follows theirs), so the walls stay put and the path is seen whole.
"""

from __future__ import annotations

import errno
from collections.abc import Iterator
from pathlib import Path
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from swarm_mj.files.atomic import atomic_path, captured_stderr, os_error_in, reason
from swarm_mj.geometry import regions
from swarm_mj.outputs.figure import (
    INACTIVE_RGBA,
    WALL_RGBA,
    compound_outline,
    region_boundaries,
    run_bounds,
    run_colors,
)
from swarm_mj.types import FloatArray

View = Literal["follow", "world"]
VIEWS: tuple[View, ...] = ("follow", "world")

FRAME_SIZE = 720  # px: side of the square follow view, longer side of the world view; a multiple of 16
MIN_SIDE = 320  # px, the world view's shorter side at least (a long thin path gets a margin)
BACKGROUND = (255, 255, 255)
GRID_RGB = (225, 225, 225)
TEXT_RGB = (40, 40, 40)
BOUNDARY_DOTS = 400  # samples of each boundary ellipse per frame
MIN_ROBOT_PIXELS = 2  # px radius, so that small robots stay visible
GRID_LINES = 6  # about this many grid lines across the view
FONT_SCALE = 2  # px per font dot

# A bitmap font for the labels, five rows high: '#' is a dot (glyphs are 3 dots wide, m is 5).
_GLYPHS: dict[str, tuple[str, ...]] = {
    '0': ('###', '#.#', '#.#', '#.#', '###'),
    '1': ('.#.', '##.', '.#.', '.#.', '###'),
    '2': ('###', '..#', '###', '#..', '###'),
    '3': ('###', '..#', '###', '..#', '###'),
    '4': ('#.#', '#.#', '###', '..#', '..#'),
    '5': ('###', '#..', '###', '..#', '###'),
    '6': ('###', '#..', '###', '#.#', '###'),
    '7': ('###', '..#', '.#.', '.#.', '.#.'),
    '8': ('###', '#.#', '###', '#.#', '###'),
    '9': ('###', '#.#', '###', '..#', '###'),
    '.': ('...', '...', '...', '...', '.#.'),
    '-': ('...', '...', '###', '...', '...'),
    '=': ('...', '###', '...', '###', '...'),
    ' ': ('...', '...', '...', '...', '...'),
    't': ('.#.', '###', '.#.', '.#.', '.##'),
    's': ('.##', '#..', '.#.', '..#', '##.'),
    'm': ('.....', '##.#.', '#.#.#', '#.#.#', '#.#.#'),
}



def _view_span(result: Any) -> float:
    """Side of the square follow view, m: everything the swarm and the region reach around p_r, plus 10%."""
    rel = result.positions - result.ref_positions[:, None, :]  # (T, N, 2)
    reach = max(float(np.max(np.abs(rel))), float(np.max(result.region[:, :2])))
    return 2.2 * reach


def _even16(px: float) -> int:
    return max(16, int(round(px / 16.0)) * 16)


def nice_step(span: float, lines: int = GRID_LINES) -> float:
    """A round grid step (1, 2 or 5 times a power of ten), m, giving about ``lines`` lines over span."""
    raw = max(span, 1e-9) / lines
    power = 10.0 ** np.floor(np.log10(raw))
    return float(min((m * power for m in (1.0, 2.0, 5.0, 10.0)), key=lambda s: abs(s - raw)))


def grid_step(width_m: float, height_m: float) -> float:
    """The grid step of a view, m: about GRID_LINES lines over its shorter side, but at most about
    ten labels along its longer one (a long world view would crowd them)."""
    short, long = sorted((width_m, height_m))
    return max(nice_step(short), nice_step(long, 10))


def _label(value: float, step: float) -> str:
    decimals = max(0, -int(np.floor(np.log10(step)))) if step < 1 else 0
    text = f"{value:.{decimals}f}"
    return "0" if text in ("-0", "-0.0") else text


def _text(frame: NDArray[np.uint8], text: str, row: int, col: int, rgb: tuple[int, int, int] = TEXT_RGB,
          scale: int = FONT_SCALE) -> None:
    """Draw ``text`` with its top-left corner at (row, col), clipped to the frame."""
    for ch in text:
        glyph = _GLYPHS.get(ch, _GLYPHS[" "])
        for r, dots in enumerate(glyph):
            for c, dot in enumerate(dots):
                if dot == "#":
                    r0, c0 = row + r * scale, col + c * scale
                    frame[max(r0, 0) : max(r0 + scale, 0), max(c0, 0) : max(c0 + scale, 0)] = rgb
        col += (len(glyph[0]) + 1) * scale


def _text_width(text: str, scale: int = FONT_SCALE) -> int:
    return (sum(len(_GLYPHS.get(ch, _GLYPHS[" "])[0]) + 1 for ch in text) - 1) * scale


def _disc_offsets(radius_px: int) -> NDArray[np.int64]:
    r = max(radius_px, MIN_ROBOT_PIXELS)
    dy, dx = np.mgrid[-r : r + 1, -r : r + 1]
    keep = dx * dx + dy * dy <= r * r
    return np.stack([dy[keep], dx[keep]], axis=1)  # (K, 2)


def _stamp(frame: NDArray[np.uint8], rows: NDArray[np.int64], cols: NDArray[np.int64],
           colors: NDArray[np.uint8]) -> None:
    inside = (rows >= 0) & (rows < frame.shape[0]) & (cols >= 0) & (cols < frame.shape[1])
    frame[rows[inside], cols[inside]] = colors[inside]


def frame_geometry(result: Any, view: View) -> tuple[int, int, float, FloatArray | None]:
    """Width and height, px, scale, px per m, and the fixed centre (None: follow p_r) of a view."""
    if view == "follow":
        return FRAME_SIZE, FRAME_SIZE, FRAME_SIZE / _view_span(result), None
    (x0, x1), (y0, y1) = run_bounds(result)
    w_m, h_m = x1 - x0, y1 - y0
    scale = FRAME_SIZE / max(w_m, h_m)
    width, height = _even16(w_m * scale), _even16(h_m * scale)
    if min(width, height) < MIN_SIDE:  # a long thin path: keep the scale, widen the short side
        width, height = max(width, MIN_SIDE), max(height, MIN_SIDE)
    return width, height, scale, np.array([(x0 + x1) / 2, (y0 + y1) / 2])


def write_video(result: Any, path: str | Path, fps: int = 20, speedup: float = 2.0,
                view: View = "follow") -> Path:
    """Write an MP4 of the run (or a run loaded with :func:`swarm_mj.outputs.arrays.load_run`).

    Args:
        result: The run.
        path: Output ``.mp4``.
        fps: Frames per second of the video.
        speedup: Simulated seconds per video second.
        view: ``follow`` (centred on p_r) or ``world`` (fixed bounds holding the whole run).

    Raises:
        RuntimeError: imageio-ffmpeg is not installed.
        ValueError: The run has no samples, or ``view`` is not one of :data:`VIEWS`.
    """
    if view not in VIEWS:
        raise ValueError(f"view {view!r}: use one of {', '.join(VIEWS)}")
    try:
        import imageio_ffmpeg  # noqa: F401 - only whether it is installed
    except ImportError as exc:
        raise RuntimeError("the video needs imageio-ffmpeg: pip install 'swarm_mj[video]'") from exc
    times = np.asarray(result.times)
    if len(times) == 0:
        raise ValueError("the run has no samples to draw")
    frame_times = np.arange(times[0], times[-1] + 1e-9, speedup / fps)
    samples = np.minimum(np.searchsorted(times, frame_times), len(times) - 1)
    width, height, scale, fixed_centre = frame_geometry(result, view)

    def frames() -> Iterator[NDArray[np.uint8]]:
        for k in samples:
            centre = result.ref_positions[k] if fixed_centre is None else fixed_centre
            yield draw_frame(result, int(k), centre, width, height, scale)

    path = Path(path)
    with atomic_path(path) as tmp:
        _encode(frames(), tmp, (width, height), fps)
    return path


def _encode(frames: Iterator[NDArray[np.uint8]], path: Path, size: tuple[int, int], fps: int) -> None:
    """Pipe RGB frames of ``size`` (width, height) px into the ffmpeg that imageio-ffmpeg ships, as
    H.264 in an MP4 at ``path``.

    ffmpeg reports a failed write (a full disk) only in its own log, and imageio-ffmpeg does not
    check its exit status; its log is therefore collected, and any error in it raised as an OSError.
    """
    import imageio_ffmpeg

    with captured_stderr() as log:
        # "-f mp4": the temporary name ends in .tmp, from which ffmpeg cannot guess the format.
        writer = imageio_ffmpeg.write_frames(str(path), size, fps=fps,
                                             macro_block_size=16, ffmpeg_log_level="error",
                                             output_params=["-f", "mp4"])
        writer.send(None)  # start the encoder
        try:
            for frame in frames:
                writer.send(np.ascontiguousarray(frame))
        except OSError as err:  # ffmpeg stopped reading: its log says why
            failure: OSError | None = err
        else:
            failure = None
        finally:
            writer.close()  # waits for ffmpeg to finish the file
    if failure is not None or log.text.strip():
        found = os_error_in(log.text)
        if found is not None:
            raise found
        lines = log.text.strip().splitlines() or [reason(failure or OSError("ffmpeg failed"))]
        raise OSError(errno.EIO, f"ffmpeg: {lines[-1]}")


def draw_frame(result: Any, k: int, centre: FloatArray, width: int, height: int,
               scale: float) -> NDArray[np.uint8]:
    """Sample ``k`` of the run as an RGB image (height, width, 3): the view of ``width`` x ``height``
    px centred on ``centre`` (m) at ``scale`` px per m, with its grid, labels and scale bar."""

    def to_px(xy: FloatArray) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        col = np.round((xy[..., 0] - centre[0]) * scale + width / 2).astype(np.int64)
        row = np.round(height / 2 - (xy[..., 1] - centre[1]) * scale).astype(np.int64)
        return row, col

    frame = np.empty((height, width, 3), dtype=np.uint8)
    frame[:] = BACKGROUND
    half = np.array([width, height]) / (2 * scale)  # m
    lo, hi = centre - half, centre + half
    step = grid_step(*(2 * half).tolist())
    xs = np.arange(np.ceil(lo[0] / step), np.floor(hi[0] / step) + 1) * step  # grid lines, m
    ys = np.arange(np.ceil(lo[1] / step), np.floor(hi[1] / step) + 1) * step
    for x in xs:
        _, c = to_px(np.array([x, 0.0]))
        frame[:, int(np.clip(c, 0, width - 1))] = GRID_RGB
    for y in ys:
        r, _ = to_px(np.array([0.0, y]))
        frame[int(np.clip(r, 0, height - 1)), :] = GRID_RGB

    for wall in result.scenario.walls:
        (r0, c0) = to_px(np.array(wall.center) + [-wall.size[0] / 2, wall.size[1] / 2])
        (r1, c1) = to_px(np.array(wall.center) + [wall.size[0] / 2, -wall.size[1] / 2])
        frame[max(r0, 0) : max(r1, 0), max(c0, 0) : max(c1, 0)] = WALL_RGBA[:3]
    pillars = result.scenario.pillars() if hasattr(result.scenario, "pillars") else ()
    for x, y, r in pillars:  # discs of the pillar's radius, in the walls' colour
        disc_p = _disc_offsets(max(int(round(r * scale)), 1))
        row_p, col_p = to_px(np.array([x, y]))
        _stamp(frame, row_p + disc_p[:, 0], col_p + disc_p[:, 1],
               np.tile(np.array(WALL_RGBA[:3], dtype=np.uint8), (len(disc_p), 1)))
    rows_k = slice(k, k + 1)
    outer, inner, has_inner = region_boundaries(result.region[rows_k], result.ref_positions[rows_k],
                                                BOUNDARY_DOTS)
    curves = [outer[0]] + ([inner[0]] if has_inner[0] else [])
    held = getattr(result, "group_shapes", None)  # a compound region: its own outline
    if held is not None and not regions.is_basic(held[k][0]):
        curves = [result.ref_positions[k] + loop for loop in compound_outline(held[k][0])]
    for curve in curves:
        rows, cols = to_px(curve)
        _stamp(frame, rows, cols, np.zeros((len(rows), 3), dtype=np.uint8))

    n = result.positions.shape[1]
    colors = run_colors(result.scenario, n)[:, :3]
    grey = np.array(INACTIVE_RGBA[:3], dtype=np.uint8)
    disc = _disc_offsets(int(round(result.scenario.robots.radius * scale)))
    rows, cols = to_px(result.positions[k])  # (N,)
    robot_rgb = np.where(result.active[k][:, None], colors, grey)
    _stamp(frame, (rows[:, None] + disc[None, :, 0]).ravel(), (cols[:, None] + disc[None, :, 1]).ravel(),
           np.repeat(robot_rgb, len(disc), axis=0))

    # Labels last, so that nothing hides them: x along the bottom edge, y along the left one, m.
    glyph_h = 5 * FONT_SCALE
    for x in xs:
        _, c = to_px(np.array([x, 0.0]))
        text = _label(x, step)
        if int(c) - _text_width(text) // 2 > _text_width("-000") + 8:  # clear of the y labels
            _text(frame, text, height - glyph_h - 4, int(c) - _text_width(text) // 2)
    for y in ys:
        r, _ = to_px(np.array([0.0, y]))
        if 8 * FONT_SCALE + 6 < r < height - 2 * glyph_h - 8:  # clear of the time and the x labels
            _text(frame, _label(y, step), int(r) - glyph_h // 2, 4)
    _text(frame, f"t = {float(result.times[k]):5.1f} s", 6, 6, scale=FONT_SCALE + 1)
    bar_m = step  # the scale bar is one grid step long
    bar_px = int(round(bar_m * scale))
    bar_r, bar_c = height - 3 * glyph_h - 6, width - 10  # ints: not the walls' pixel arrays r0, c1
    frame[bar_r : bar_r + 4, bar_c - bar_px : bar_c] = TEXT_RGB
    text = f"{_label(bar_m, step)} m"
    _text(frame, text, bar_r - glyph_h - 4, bar_c - bar_px // 2 - _text_width(text) // 2)
    return frame

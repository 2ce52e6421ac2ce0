"""A short top-down video of a run, headless.

Frames are drawn directly with numpy (discs, boxes and boundary dots into an RGB array), which is
10-100x faster than rendering the MuJoCo scene offscreen (see NOTES), and encoded with the ffmpeg
binary that the optional ``imageio-ffmpeg`` package ships in its wheel (``pip install
'swarm_mj[video]'``). The view follows the reference point with a fixed span, so robots keep their
size on screen.
"""

from __future__ import annotations

import errno
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from swarm_mj.atomic import atomic_path, captured_stderr, os_error_in, reason
from swarm_mj.figure import INACTIVE_RGBA, WALL_RGBA, region_boundaries, run_colors

FloatArray = NDArray[np.float64]

FRAME_SIZE = 640  # px, square; a multiple of 16 as H.264 prefers
BACKGROUND = (255, 255, 255)
BOUNDARY_DOTS = 400  # samples of each boundary ellipse per frame
MIN_ROBOT_PIXELS = 2  # px radius, so that small robots stay visible


def _view_span(result: Any) -> float:
    """Side of the square view, m: everything the swarm and the region reach around p_r, plus 10%."""
    rel = result.positions - result.ref_positions[:, None, :]  # (T, N, 2)
    reach = max(float(np.max(np.abs(rel))), float(np.max(result.region[:, :2])))
    return 2.2 * reach


def _disc_offsets(radius_px: int) -> NDArray[np.int64]:
    r = max(radius_px, MIN_ROBOT_PIXELS)
    dy, dx = np.mgrid[-r : r + 1, -r : r + 1]
    keep = dx * dx + dy * dy <= r * r
    return np.stack([dy[keep], dx[keep]], axis=1)  # (K, 2)


def _stamp(frame: NDArray[np.uint8], rows: NDArray[np.int64], cols: NDArray[np.int64],
           colors: NDArray[np.uint8]) -> None:
    inside = (rows >= 0) & (rows < frame.shape[0]) & (cols >= 0) & (cols < frame.shape[1])
    frame[rows[inside], cols[inside]] = colors[inside]


def write_video(result: Any, path: str | Path, fps: int = 20, speedup: float = 2.0) -> Path:
    """Write an MP4 of the run (or a run loaded with :func:`swarm_mj.arrays.load_run`).

    Args:
        result: The run.
        path: Output ``.mp4``.
        fps: Frames per second of the video.
        speedup: Simulated seconds per video second.

    Raises:
        RuntimeError: imageio-ffmpeg is not installed.
        ValueError: The run has no samples.
    """
    try:
        import imageio_ffmpeg  # noqa: F401 - only whether it is installed
    except ImportError as exc:
        raise RuntimeError("the video needs imageio-ffmpeg: pip install 'swarm_mj[video]'") from exc
    times = np.asarray(result.times)
    if len(times) == 0:
        raise ValueError("the run has no samples to draw")
    frame_times = np.arange(times[0], times[-1] + 1e-9, speedup / fps)
    samples = np.minimum(np.searchsorted(times, frame_times), len(times) - 1)
    span = _view_span(result)
    scale = FRAME_SIZE / span  # px per m
    n = result.positions.shape[1]
    colors = run_colors(result.scenario, n)[:, :3]
    grey = np.array(INACTIVE_RGBA[:3], dtype=np.uint8)
    disc = _disc_offsets(int(round(result.scenario.robots.radius * scale)))
    outer, inner, has_inner = region_boundaries(result.region, result.ref_positions, BOUNDARY_DOTS)

    def to_px(xy: FloatArray, centre: FloatArray) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        col = np.round((xy[..., 0] - centre[0]) * scale + FRAME_SIZE / 2).astype(np.int64)
        row = np.round(FRAME_SIZE / 2 - (xy[..., 1] - centre[1]) * scale).astype(np.int64)
        return row, col

    def frames() -> Iterator[NDArray[np.uint8]]:
        for k in samples:
            centre = result.ref_positions[k]
            frame = np.empty((FRAME_SIZE, FRAME_SIZE, 3), dtype=np.uint8)
            frame[:] = BACKGROUND
            for wall in result.scenario.walls:
                (r0, c0) = to_px(np.array(wall.center) + [-wall.size[0] / 2, wall.size[1] / 2], centre)
                (r1, c1) = to_px(np.array(wall.center) + [wall.size[0] / 2, -wall.size[1] / 2], centre)
                frame[max(r0, 0) : max(r1, 0), max(c0, 0) : max(c1, 0)] = WALL_RGBA[:3]
            boundary = [outer[k]] + ([inner[k]] if has_inner[k] else [])
            for curve in boundary:
                rows, cols = to_px(curve, centre)
                _stamp(frame, rows, cols, np.zeros((len(rows), 3), dtype=np.uint8))
            rows, cols = to_px(result.positions[k], centre)  # (N,)
            robot_rgb = np.where(result.active[k][:, None], colors, grey)
            disc_rows = (rows[:, None] + disc[None, :, 0]).ravel()
            disc_cols = (cols[:, None] + disc[None, :, 1]).ravel()
            _stamp(frame, disc_rows, disc_cols, np.repeat(robot_rgb, len(disc), axis=0))
            yield frame

    path = Path(path)
    with atomic_path(path) as tmp:
        _encode(frames(), tmp, fps)
    return path


def _encode(frames: Iterator[NDArray[np.uint8]], path: Path, fps: int) -> None:
    """Pipe RGB frames into the ffmpeg that imageio-ffmpeg ships, as H.264 in an MP4 at ``path``.

    ffmpeg reports a failed write (a full disk) only in its own log, and imageio-ffmpeg does not
    check its exit status; its log is therefore collected, and any error in it raised as an OSError.
    """
    import imageio_ffmpeg

    with captured_stderr() as log:
        # "-f mp4": the temporary name ends in .tmp, from which ffmpeg cannot guess the format.
        writer = imageio_ffmpeg.write_frames(str(path), (FRAME_SIZE, FRAME_SIZE), fps=fps,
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

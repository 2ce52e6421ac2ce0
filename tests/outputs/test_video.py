from __future__ import annotations

import numpy as np
import pytest

from swarm_mj import parse_scenario
from swarm_mj.files.atomic import temporaries
from swarm_mj.run.loop import Simulation

imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")

TEXT = """
robots: {count: 5, radius: 0.2}
initial: {size: [8.0, 8.0], speed_max: 0.5, min_separation: 1.0}
reference: {velocity: [1.0, 0.0]}
regions: [{start: 0.0, shape: ring, inner: 1.0, outer: 3.0}]
walls: [{center: [12.0, 5.0], size: [2.0, 3.0]}]
simulation: {duration: 2.0}
"""


def test_video_has_one_frame_per_sample_interval(tmp_path):
    from swarm_mj.outputs.video import write_video

    result = Simulation(parse_scenario(TEXT, "v.yaml")).run()
    path = write_video(result, tmp_path / "run.mp4", fps=10, speedup=1.0)
    frames, seconds = imageio_ffmpeg.count_frames_and_secs(str(path))
    assert frames == 21  # t = 0, 0.1, ..., 2.0 s at 10 frames per simulated second
    assert seconds == pytest.approx(2.1, abs=0.11)
    assert temporaries(tmp_path) == [] and [p.name for p in tmp_path.iterdir()] == ["run.mp4"]


@pytest.fixture(scope="module")
def moving_run():
    return Simulation(parse_scenario(TEXT, "v.yaml")).run()


def _wall_pixels(frame):
    from swarm_mj.outputs.figure import WALL_RGBA

    return np.argwhere(np.all(frame == np.array(WALL_RGBA[:3], dtype=np.uint8), axis=2))


def test_world_view_keeps_the_walls_still_and_follow_view_keeps_the_reference_centred(moving_run):
    from swarm_mj.outputs.video import draw_frame, frame_geometry

    r = moving_run
    w, h, scale, centre = frame_geometry(r, "world")
    first, last = (draw_frame(r, k, centre, w, h, scale) for k in (0, len(r.times) - 1))
    np.testing.assert_array_equal(_wall_pixels(first), _wall_pixels(last))
    # Every robot at every time lies inside the fixed world frame.
    cols = (r.positions[..., 0] - centre[0]) * scale + w / 2
    rows = h / 2 - (r.positions[..., 1] - centre[1]) * scale
    assert np.all((cols > 0) & (cols < w) & (rows > 0) & (rows < h))

    w, h, scale, centre = frame_geometry(r, "follow")
    assert centre is None and w == h
    assert r.ref_positions[-1, 0] - r.ref_positions[0, 0] > 1.5  # p_r moves at 1 m/s along x
    for k in (0, len(r.times) - 1):
        frame = draw_frame(r, k, r.ref_positions[k], w, h, scale)
        boundary = np.argwhere(np.all(frame == 0, axis=2))  # the region's boundary dots are black
        middle = (boundary.min(axis=0) + boundary.max(axis=0)) / 2  # of the outer circle (robots hide dots)
        np.testing.assert_allclose(middle, [h / 2, w / 2], atol=1.5)  # centred on p_r


def test_grid_step_is_round_and_the_scale_bar_is_one_step_long(moving_run):
    from swarm_mj.outputs.video import TEXT_RGB, draw_frame, frame_geometry, grid_step, nice_step

    assert [nice_step(s, 6) for s in (6.0, 13.0, 40.0, 190.0, 0.9)] == [1.0, 2.0, 5.0, 20.0, 0.1]
    assert grid_step(40.0, 16.0) == 5.0  # a wide view: about ten labels along it, not twenty
    r = moving_run
    w, h, scale, _ = frame_geometry(r, "follow")
    frame = draw_frame(r, 0, r.ref_positions[0], w, h, scale)
    dark = np.all(frame == np.array(TEXT_RGB, dtype=np.uint8), axis=2)
    bar_rows = [row for row in range(h) if dark[row].sum() > 0.05 * w]  # the bar: a long dark run
    assert bar_rows
    length_px = dark[bar_rows[0]].sum()
    step = grid_step(w / scale, h / scale)
    assert step == nice_step(w / scale)  # a square view: about six lines across
    assert length_px == pytest.approx(step * scale, abs=1.0)


def test_video_view_must_be_known(moving_run, tmp_path):
    from swarm_mj.outputs.video import write_video

    with pytest.raises(ValueError, match="follow, world"):
        write_video(moving_run, tmp_path / "x.mp4", view="orbit")


def test_world_video_has_the_run_shape(moving_run, tmp_path):
    from swarm_mj.outputs.video import frame_geometry, write_video

    path = write_video(moving_run, tmp_path / "world.mp4", fps=10, speedup=1.0, view="world")
    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    w, h, _, _ = frame_geometry(moving_run, "world")
    assert tuple(meta["size"]) == (w, h)
    reader.close()

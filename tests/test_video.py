from __future__ import annotations

import pytest

from swarm_mj import parse_scenario
from swarm_mj.atomic import temporaries
from swarm_mj.sim import Simulation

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
    from swarm_mj.video import write_video

    result = Simulation(parse_scenario(TEXT, "v.yaml")).run()
    path = write_video(result, tmp_path / "run.mp4", fps=10, speedup=1.0)
    frames, seconds = imageio_ffmpeg.count_frames_and_secs(str(path))
    assert frames == 21  # t = 0, 0.1, ..., 2.0 s at 10 frames per simulated second
    assert seconds == pytest.approx(2.1, abs=0.11)
    assert temporaries(tmp_path) == [] and [p.name for p in tmp_path.iterdir()] == ["run.mp4"]

"""A MuJoCo-rendered picture of a shipped scenario: the run's state at a chosen time, seen by the
model's own top camera (``top``, following the swarm), with the region's boundary drawn in.

    MUJOCO_GL=egl python tools/render_mujoco.py [SCENARIO] [OUT.png] [--times 0,20]

Runs the scenario, then for each time puts the run's positions into the model (qpos) and renders
it offscreen at 1280 x 720 with mujoco.Renderer. Several times give one picture per time, side by
side. Needs matplotlib (the 'plot' extra) only to write the PNG.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")  # headless; must be set before mujoco is imported

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from swarm_mj import load_scenario  # noqa: E402
from swarm_mj.outputs.figure import region_boundaries  # noqa: E402
from swarm_mj.run.loop import Simulation  # noqa: E402
from swarm_mj.world.model import OFFSCREEN_SIZE  # noqa: E402

REGION_RGBA = np.array([1.0, 0.85, 0.2, 1.0], dtype=np.float32)  # amber, as the recording's p_r
BOUNDARY_DOTS = 160


def _draw_boundary(scene: mujoco.MjvScene, curve: np.ndarray, radius: float) -> None:
    """Small flat discs along a boundary curve (N, 2), m, added to the scene as decoration."""
    for x, y in curve:
        if scene.ngeom >= scene.maxgeom:
            return
        mujoco.mjv_initGeom(scene.geoms[scene.ngeom], mujoco.mjtGeom.mjGEOM_SPHERE,
                            np.array([radius, 0, 0]), np.array([x, y, 0.0]), np.eye(3).ravel(), REGION_RGBA)
        scene.ngeom += 1


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario", nargs="?", default="narrow_space")
    p.add_argument("out", nargs="?", type=Path, default=Path("docs/mujoco_render.png"))
    p.add_argument("--times", default="0,20", help="simulated times to show, s (comma-separated)")
    args = p.parse_args()
    times = [float(t) for t in args.times.split(",")]

    sim = Simulation(load_scenario(args.scenario))
    result = sim.run()
    model, data = sim.model, mujoco.MjData(sim.model)
    width, height = OFFSCREEN_SIZE
    frames = []
    with mujoco.Renderer(model, height, width) as renderer:
        for t in times:
            k = int(np.argmin(np.abs(result.times - t)))
            data.qpos[sim.index.qpos] = result.positions[k]
            mujoco.mj_forward(model, data)
            renderer.update_scene(data, camera="top")
            rows = slice(k, k + 1)
            outer, inner, has_inner = region_boundaries(result.region[rows], result.ref_positions[rows],
                                                        BOUNDARY_DOTS)
            _draw_boundary(renderer.scene, outer[0], 0.12)
            if has_inner[0]:
                _draw_boundary(renderer.scene, inner[0], 0.12)
            frames.append((result.times[k], renderer.render().copy()))

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(frames), figsize=(6.4 * len(frames), 3.9), dpi=150, squeeze=False)
    for ax, (t, image) in zip(axes[0], frames, strict=True):
        ax.imshow(image)
        ax.set_title(f"{result.scenario.name}, t = {t:.1f} s (MuJoCo, camera 'top')", fontsize=10)
        ax.axis("off")
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

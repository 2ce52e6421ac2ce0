"""A screenshot of the real rerun viewer on a recording, at a chosen time (used by screenshot_rerun.sh).

    python tools/screenshot_rerun.py RUN.rrd OUT.png [--time 20] [--size 1600x1000]

Spawns the viewer of the installed rerun-sdk (it needs a display: run it under Xvfb), opens the
file on its stored blueprint, moves the time cursor (rerun-sdk >= 0.46: ViewerClient.set_time;
``rerun FILE --screenshot-to`` can only show the start) and saves the whole window.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
import warnings
from pathlib import Path


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("rrd", type=Path)
    p.add_argument("out", type=Path)
    p.add_argument("--time", type=float, default=20.0, help="sim_time of the screenshot, s")
    p.add_argument("--size", default="1600x1000", help="window size in logical points")
    p.add_argument("--port", type=int, default=9871)
    args = p.parse_args()
    warnings.simplefilter("ignore", DeprecationWarning)  # ViewerClient is experimental in rerun-sdk 0.46
    from rerun.experimental import ViewerClient

    exe = Path(sys.executable).parent / "rerun"
    viewer = ViewerClient.spawn(port=args.port, hide_welcome_screen=True,
                                executable_path=str(exe) if exe.exists() else shutil.which("rerun"),
                                extra_args=["--renderer", "vulkan", "--window-size", args.size])
    try:
        viewer.open(str(args.rrd.resolve()))
        time.sleep(5)  # load the file and lay out the views (software rendering is slow)
        viewer.set_time("sim_time", duration=args.time, play_state="paused")
        time.sleep(3)
        args.out.parent.mkdir(parents=True, exist_ok=True)
        viewer.save_screenshot(str(args.out.resolve()))
    finally:
        viewer.quit()
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

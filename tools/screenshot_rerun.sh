#!/usr/bin/env bash
# A screenshot of the real rerun viewer on a shipped scenario's recording, headless.
#
#   tools/screenshot_rerun.sh [PYTHON] [SCENARIO] [OUT.png] [TIME]
#
# Needs Xvfb and a Vulkan driver (Debian: apt-get update && apt-get install xvfb mesa-vulkan-drivers)
# and rerun-sdk >= 0.46 in PYTHON's environment (its viewer and ViewerClient). Defaults: python3,
# narrow_space, docs/rerun_viewer.png, t = 20 s (the ellipse in the gap).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${1:-python3}
SCENARIO=${2:-narrow_space}
OUT=${3:-docs/rerun_viewer.png}
TIME=${4:-20}
SIZE=${SIZE:-1600x1000}
work=$(mktemp -d)
xvfb=""
trap '[ -n "$xvfb" ] && kill "$xvfb" 2>/dev/null; rm -rf "$work"' EXIT

# A failed expectation exits 1 but still writes the recording.
"$PY" -m swarm_mj run "$SCENARIO" --quiet --rrd "$work/run.rrd" --record-every 5 >/dev/null || true

display=:${DISPLAY_NUMBER:-99}
# -extension Composite as NOTES.md gives it (other settings left the window black). The screen is
# twice as wide as the window, so the pointer (at its centre) hovers over nothing in the window.
Xvfb "$display" -screen 0 "$((${SIZE%x*} * 2 + 100))x${SIZE#*x}x24" -extension Composite -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
sleep 2
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$work}
DISPLAY=$display timeout 180 "$PY" tools/screenshot_rerun.py "$work/run.rrd" "$OUT" --time "$TIME" --size "$SIZE"

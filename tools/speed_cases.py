"""Write scenarios/speeds/: narrow_space's geometry at other reference speeds and headings.

    python tools/speed_cases.py

Each case keeps narrow_space's swarm, start area, plant, shapes and checks, and moves its timeline
and walls with the reference speed v so that the shape is formed before the walls and the checks
fall where the actuators let the swarm have gathered:

- along x: the circle is checked at t = 10 s (robots close in at up to shape_speed_max = 2 m/s
  relative to the reference, so the one 20 m behind is in by then), the ellipse is complete at
  t = 15 s, its front (p_r + 18 m) then 5 m short of the walls, which are 10 m deep; the ellipse is
  checked when p_r is at the gap's centre, and the circle comes back 0.8 s after the rear
  (p_r - 18 m) has left the walls, checked 4 s later.
- along y (the ellipse turned 90 degrees, the walls turned with it): the plant's 0.1 v_y^3 pushes
  along x, 12.5 N of the 30 N actuators at 5 m/s, so a robot behind can outrun the reference by
  about 1 m/s at most (0.1 v_y^3 reaches the envelope's 75% share, 22.5 N, at 6.1 m/s): the circle
  is checked at t = 20 s and everything after it is 10 s later than along x.
"""

from __future__ import annotations

import math
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "scenarios" / "speeds"

CASES = [("x", 1.0), ("x", 3.0), ("x", 5.0), ("x", 7.0), ("x", 8.0), ("y", 3.0), ("y", 5.0)]
FILL = ["inside_fraction >= 0.95", "mean_sq_radius >= 0.42", "mean_sq_radius <= 0.58",
        "rim_share <= 0.30", "empty_circle <= 1.8", "empty_area <= 0.05"]


def case(axis: str, v: float) -> str:
    circle_check = 10.0 if axis == "x" else 20.0
    formed = circle_check + 5.0  # the ellipse is complete (its blend: 4 s)
    front = formed * v + 18.0  # m along the heading
    wall_lo = front + 5.0
    t_gap = round((wall_lo + 5.0) / v, 1)  # p_r at the gap's centre
    t_back = math.ceil((wall_lo + 10.0 + 18.0) / v + 0.8)
    # along y the rear of the ellipse (18 m out) closes to 10 m at about 1 m/s (the actuators)
    t_end = t_back + (4.0 if axis == "x" else 10.0)
    vel = [v, 0.0] if axis == "x" else [0.0, v]
    ellipse = "[18.0, 5.0]" if axis == "x" else "[5.0, 18.0]"
    c = wall_lo + 5.0
    if axis == "x":
        walls = [f"{{center: [{c:g}, {y:g}], size: [10.0, 13.0]}}" for y in (13.5, -13.5)]
    else:
        walls = [f"{{center: [{x:g}, {c:g}], size: [13.0, 10.0]}}" for x in (13.5, -13.5)]
    checks = [f"{x} at t={t:g}" for t in (circle_check, t_gap, t_end) for x in FILL]
    checks += ["robot_wall_contacts == 0 always", "wall_penetrations == 0 always",
               "robot_robot_contacts == 0 after t=5", "min_distance > 0.4 after t=5"]
    lines = [
        f"# narrow_space's geometry moving at {v:g} m/s along {axis} (written by tools/speed_cases.py; see",
        "# its docstring for where the walls and checks are and why). The walls span",
        f"# {axis} in [{wall_lo:g}, {wall_lo + 10:g}] m; the gap is 14 m wide.",
        f'description: "narrow_space at {v:g} m/s along {axis}"',
        "seed: 0",
        "robots: {count: 100, radius: 0.2, mass: 1.0, force_limit: 30.0}",
        "initial: {center: [0.0, 0.0], size: [40.0, 40.0], speed_max: 4.0, min_separation: 0.6}",
        f"reference: {{position: [0.0, 0.0], velocity: [{vel[0]:g}, {vel[1]:g}]}}",
        "regions:",
        "  - {start: 0.0, shape: circle, radius: 10.0}",
        f"  - {{start: {formed - 4.0:g}, blend: 4.0, shape: ellipse, radii: {ellipse}}}",
        f"  - {{start: {t_back:g}, blend: 3.0, shape: circle, radius: 10.0}}",
        "walls:",
        *[f"  - {w}" for w in walls],
        f"simulation: {{timestep: 0.002, control_period: 0.01, duration: {t_end + 1.0:g}}}",
        f"figure_times: [0.0, {circle_check:g}, {t_gap:g}, {t_end:g}]",
        "expect:",
        *[f"  - {x}" for x in checks],
    ]
    return "\n".join(lines) + "\n"


def main() -> None:
    OUT.mkdir(exist_ok=True)
    for axis, v in CASES:
        (OUT / f"{axis}{v:g}.yaml").write_text(case(axis, v))


if __name__ == "__main__":
    main()

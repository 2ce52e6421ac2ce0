"""Small scenario texts shared by the output tests (recording, figure, saved arrays)."""

from __future__ import annotations


def ring_run(
    name: str,
    seed: int = 0,
    radius: float = 0.2,
    wall_x: float = 20.0,
    wall_y: float = 0.0,
    duration: float = 1.5,
    hole: bool = True,
) -> str:
    """Six robots for ``duration`` s; with ``hole`` the circle turns into a ring from t = 0.5 s, so
    the region has a hole at the end; one wall ahead of the start area."""
    ring = "\n  - {start: 0.5, blend: 0.5, shape: ring, inner: 1.0, outer: 3.5}" if hole else ""
    return f"""
name: {name}
seed: {seed}
robots: {{count: 6, radius: {radius}, mass: 1.5, force_limit: 30.0}}
initial: {{center: [0.0, 0.0], size: [12.0, 12.0], speed_max: 1.0, min_separation: 2.0}}
reference: {{position: [0.0, 0.0], velocity: [1.0, 0.0]}}
regions:
  - {{start: 0.0, shape: circle, radius: 3.0}}{ring}
walls:
  - {{center: [{wall_x}, {wall_y}], size: [1.0, 4.0]}}
simulation: {{timestep: 0.002, control_period: 0.01, duration: {duration}, dynamics: ideal}}
"""

# Where the idealised model stops being a good prediction. Twelve robots with large bodies
# (radius 0.35 m) squeeze through a gap of 4 m as an ellipse 3.6 m wide. Point robots (ideal
# dynamics, the default here) stay inside the ellipse and never enter a wall: the idealised model
# predicts success. The same run with bodies (--dynamics contact) shows what it hides: robots on
# the ellipse's rim reach |y| = 1.8 + 0.35 m > 2 m and touch the walls, and the squeezed swarm
# presses bodies together. `swarm-mj compare tight_gap --seeds 0-9` puts both side by side.
description: "Compare: large robots through a tight gap; ideal predicts success, contacts disagree"
seed: 0
robots: {count: 12, radius: 0.35, mass: 1.0, force_limit: 30.0}
initial: {center: [0.0, 0.0], size: [12.0, 12.0], speed_max: 1.0, min_separation: 1.0}
reference: {position: [0.0, 0.0], velocity: [2.0, 0.0]}
regions:
  - {start: 0.0, shape: circle, radius: 3.0}
  - {start: 6.0, blend: 2.0, shape: ellipse, radii: [5.0, 1.8]}
  - {start: 13.0, blend: 2.0, shape: circle, radius: 3.0}
walls:
  # x in [24, 28] m, gap |y| < 2 m: wider than the ellipse (|y| <= 1.8 m), narrower than its bodies
  - {center: [26.0, 5.5], size: [4.0, 7.0]}
  - {center: [26.0, -5.5], size: [4.0, 7.0]}
simulation: {timestep: 0.002, control_period: 0.01, duration: 16.0, dynamics: ideal}
figure_times: [0.0, 6.0, 11.0, 16.0]
expect:
  - inside_fraction >= 0.95 at t=6
  - inside_fraction >= 0.95 at t=12
  - inside_fraction >= 0.95 at t=16
  - wall_penetrations == 0 always
  - robot_wall_contacts == 0 always

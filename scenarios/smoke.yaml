# A quick CI check: a dozen robots with the paper's unknown dynamics and disturbance gather into a
# moving circle and pass a gap as an ellipse. Runs in a couple of seconds; exits non-zero when an
# expectation fails.
description: "CI smoke: 12 robots form a circle, squeeze through a gap as an ellipse"
seed: 0
robots: {count: 12, radius: 0.2, mass: 1.0, force_limit: 30.0}
initial: {center: [0.0, 0.0], size: [12.0, 12.0], speed_max: 1.0, min_separation: 0.8}
reference: {position: [0.0, 0.0], velocity: [2.0, 0.0]}
regions:
  - {start: 0.0, shape: circle, radius: 3.0}
  - {start: 6.0, blend: 2.0, shape: ellipse, radii: [5.0, 1.8]}
  - {start: 13.0, blend: 2.0, shape: circle, radius: 3.0}
walls:
  # x in [24, 28] m, gap |y| < 2.5 m: the circle (r = 3 m) would not fit, the ellipse does.
  - {center: [26.0, 6.0], size: [4.0, 7.0]}
  - {center: [26.0, -6.0], size: [4.0, 7.0]}
simulation: {timestep: 0.002, control_period: 0.01, duration: 16.0}
figure_times: [0.0, 6.0, 11.0, 16.0]
expect:
  - inside_fraction >= 0.95 at t=6
  - inside_fraction >= 0.95 at t=12
  - inside_fraction >= 0.95 at t=16
  - robot_wall_contacts == 0 always
  - wall_penetrations == 0 always
  - robot_robot_contacts == 0 after t=2
  - min_distance > 0.4 after t=2

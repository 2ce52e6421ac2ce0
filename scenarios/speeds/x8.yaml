# narrow_space's geometry moving at 8 m/s along x (written by tools/speed_cases.py; see
# its docstring for where the walls and checks are and why). The walls span
# x in [143, 153] m; the gap is 14 m wide.
description: "narrow_space at 8 m/s along x"
seed: 0
robots: {count: 100, radius: 0.2, mass: 1.0, force_limit: 30.0}
initial: {center: [0.0, 0.0], size: [40.0, 40.0], speed_max: 4.0, min_separation: 0.6}
reference: {position: [0.0, 0.0], velocity: [8, 0]}
regions:
  - {start: 0.0, shape: circle, radius: 10.0}
  - {start: 11, blend: 4.0, shape: ellipse, radii: [18.0, 5.0]}
  - {start: 23, blend: 3.0, shape: circle, radius: 10.0}
walls:
  - {center: [148, 13.5], size: [10.0, 13.0]}
  - {center: [148, -13.5], size: [10.0, 13.0]}
simulation: {timestep: 0.002, control_period: 0.01, duration: 28}
figure_times: [0.0, 10, 18.5, 27]
expect:
  - inside_fraction >= 0.95 at t=10
  - mean_sq_radius >= 0.42 at t=10
  - mean_sq_radius <= 0.58 at t=10
  - rim_share <= 0.30 at t=10
  - empty_circle <= 1.8 at t=10
  - empty_area <= 0.05 at t=10
  - inside_fraction >= 0.95 at t=18.5
  - mean_sq_radius >= 0.42 at t=18.5
  - mean_sq_radius <= 0.58 at t=18.5
  - rim_share <= 0.30 at t=18.5
  - empty_circle <= 1.8 at t=18.5
  - empty_area <= 0.05 at t=18.5
  - inside_fraction >= 0.95 at t=27
  - mean_sq_radius >= 0.42 at t=27
  - mean_sq_radius <= 0.58 at t=27
  - rim_share <= 0.30 at t=27
  - empty_circle <= 1.8 at t=27
  - empty_area <= 0.05 at t=27
  - robot_wall_contacts == 0 always
  - wall_penetrations == 0 always
  - robot_robot_contacts == 0 after t=5
  - min_distance > 0.4 after t=5

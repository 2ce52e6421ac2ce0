# narrow_space's geometry moving at 3 m/s along x (written by tools/speed_cases.py; see
# its docstring for where the walls and checks are and why). The walls span
# x in [68, 78] m; the gap is 14 m wide.
description: "narrow_space at 3 m/s along x"
seed: 0
robots: {count: 100, radius: 0.2, mass: 1.0, force_limit: 30.0}
initial: {center: [0.0, 0.0], size: [40.0, 40.0], speed_max: 4.0, min_separation: 0.6}
reference: {position: [0.0, 0.0], velocity: [3, 0]}
regions:
  - {start: 0.0, shape: circle, radius: 10.0}
  - {start: 11, blend: 4.0, shape: ellipse, radii: [18.0, 5.0]}
  - {start: 33, blend: 3.0, shape: circle, radius: 10.0}
walls:
  - {center: [73, 13.5], size: [10.0, 13.0]}
  - {center: [73, -13.5], size: [10.0, 13.0]}
simulation: {timestep: 0.002, control_period: 0.01, duration: 38}
figure_times: [0.0, 10, 24.3, 37]
expect:
  - inside_fraction >= 0.95 at t=10
  - mean_sq_radius >= 0.42 at t=10
  - mean_sq_radius <= 0.58 at t=10
  - rim_share <= 0.30 at t=10
  - empty_circle <= 1.8 at t=10
  - empty_area <= 0.05 at t=10
  - inside_fraction >= 0.95 at t=24.3
  - mean_sq_radius >= 0.42 at t=24.3
  - mean_sq_radius <= 0.58 at t=24.3
  - rim_share <= 0.30 at t=24.3
  - empty_circle <= 1.8 at t=24.3
  - empty_area <= 0.05 at t=24.3
  - inside_fraction >= 0.95 at t=37
  - mean_sq_radius >= 0.42 at t=37
  - mean_sq_radius <= 0.58 at t=37
  - rim_share <= 0.30 at t=37
  - empty_circle <= 1.8 at t=37
  - empty_area <= 0.05 at t=37
  - robot_wall_contacts == 0 always
  - wall_penetrations == 0 always
  - robot_robot_contacts == 0 after t=5
  - min_distance > 0.4 after t=5

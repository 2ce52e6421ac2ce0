# narrow_space's geometry moving at 5 m/s along y (written by tools/speed_cases.py; see
# its docstring for where the walls and checks are and why). The walls span
# y in [148, 158] m; the gap is 14 m wide.
description: "narrow_space at 5 m/s along y"
seed: 0
robots: {count: 100, radius: 0.2, mass: 1.0, force_limit: 30.0}
initial: {center: [0.0, 0.0], size: [40.0, 40.0], speed_max: 4.0, min_separation: 0.6}
reference: {position: [0.0, 0.0], velocity: [0, 5]}
regions:
  - {start: 0.0, shape: circle, radius: 10.0}
  - {start: 21, blend: 4.0, shape: ellipse, radii: [5.0, 18.0]}
  - {start: 36, blend: 3.0, shape: circle, radius: 10.0}
walls:
  - {center: [13.5, 153], size: [13.0, 10.0]}
  - {center: [-13.5, 153], size: [13.0, 10.0]}
simulation: {timestep: 0.002, control_period: 0.01, duration: 47}
figure_times: [0.0, 20, 30.6, 46]
expect:
  - inside_fraction >= 0.95 at t=20
  - mean_sq_radius >= 0.42 at t=20
  - mean_sq_radius <= 0.58 at t=20
  - rim_share <= 0.30 at t=20
  - empty_circle <= 1.8 at t=20
  - empty_area <= 0.05 at t=20
  - inside_fraction >= 0.95 at t=30.6
  - mean_sq_radius >= 0.42 at t=30.6
  - mean_sq_radius <= 0.58 at t=30.6
  - rim_share <= 0.30 at t=30.6
  - empty_circle <= 1.8 at t=30.6
  - empty_area <= 0.05 at t=30.6
  - inside_fraction >= 0.95 at t=46
  - mean_sq_radius >= 0.42 at t=46
  - mean_sq_radius <= 0.58 at t=46
  - rim_share <= 0.30 at t=46
  - empty_circle <= 1.8 at t=46
  - empty_area <= 0.05 at t=46
  - robot_wall_contacts == 0 always
  - wall_penetrations == 0 always
  - robot_robot_contacts == 0 after t=5
  - min_distance > 0.4 after t=5

# Paper §4.1 (Figure 1): a circular formation turns into an ellipse to pass a gap between two walls,
# then turns back into a circle. The gap (14 m) is narrower than the circle's diameter (20 m) and
# wider than the ellipse's short diameter (10 m), so the shape change is what lets the swarm through.
description: "Lan et al. 2018, §4.1: passing a narrow space by changing the formation's shape"
seed: 0
robots:
  count: 100
  radius: 0.2        # m
  mass: 1.0          # kg
  force_limit: 30.0  # N per axis
initial:
  center: [0.0, 0.0]   # m, centre of the 40 m x 40 m start area
  size: [40.0, 40.0]   # m
  speed_max: 4.0       # m/s on each axis
  min_separation: 0.6  # m
reference:
  position: [0.0, 0.0]
  velocity: [5.0, 0.0]   # m/s
regions:
  - {start: 0.0, shape: circle, radius: 10.0}
  - {start: 11.0, blend: 4.0, shape: ellipse, radii: [18.0, 5.0]}   # complete by t = 15 s
  - {start: 26.0, blend: 3.0, shape: circle, radius: 10.0}          # after the rear leaves the gap
walls:
  # x in [98, 108] m; the gap is |y| < 7 m. The ellipse is complete (front at x = 93 m) before the
  # front reaches the walls, and its rear (p_r - 18 m) leaves them at t = 25.2 s.
  - {center: [103.0, 13.5], size: [10.0, 13.0]}
  - {center: [103.0, -13.5], size: [10.0, 13.0]}
simulation:
  timestep: 0.002       # s
  control_period: 0.01  # s
  duration: 31.0        # s
figure_times: [0.0, 10.0, 20.0, 30.0]  # the paper's Figure 1 (a)-(d)
# The paper's Figure 1 (b)-(d): a filled circle, ellipse and circle (bounds: README "Coverage")
expect:
  - inside_fraction >= 0.95 at t=10
  - mean_sq_radius >= 0.42 at t=10
  - mean_sq_radius <= 0.58 at t=10
  - rim_share <= 0.30 at t=10
  - empty_circle <= 1.8 at t=10
  - empty_area <= 0.05 at t=10
  - inside_fraction >= 0.95 at t=20
  - mean_sq_radius >= 0.42 at t=20
  - mean_sq_radius <= 0.58 at t=20
  - rim_share <= 0.30 at t=20
  - empty_circle <= 1.8 at t=20
  - empty_area <= 0.05 at t=20
  - inside_fraction >= 0.95 at t=30
  - mean_sq_radius >= 0.42 at t=30
  - mean_sq_radius <= 0.58 at t=30
  - rim_share <= 0.30 at t=30
  - empty_circle <= 1.8 at t=30
  - empty_area <= 0.05 at t=30
  - robot_wall_contacts == 0 always
  - wall_penetrations == 0 always
  - robot_robot_contacts == 0 after t=5
  - min_distance > 0.4 after t=5

# NOT SHIPPED (not in scenarios/): narrow_space at 1,000 robots, the step between the shipped
# 100-robot scenario and docs/narrow_space_10k_x10.yaml. Every length and time of narrow_space
# times k = sqrt(1,000 / 100) = 3.162 (rounded to the mm and the ms), the robots and the
# controller unchanged, as narrow_space_10k_x10.yaml is at k = 10. README "One law": before the
# yield clearance, seeds 2 and 3 had two robots touch at the circle's return (t = 90.6-90.9 s).
description: "narrow_space at 1,000 robots: every length and time x sqrt(10)"
seed: 0
robots:
  count: 1000
  radius: 0.2        # m, unchanged
  mass: 1.0          # kg
  force_limit: 30.0  # N per axis
initial:
  center: [0.0, 0.0]
  size: [126.491, 126.491]  # m, 40 m x k
  speed_max: 4.0
  min_separation: 0.6
reference:
  position: [0.0, 0.0]
  velocity: [5.0, 0.0]  # m/s: k times the distance in k times the time
regions:
  - {start: 0.0, shape: circle, radius: 31.623}
  - {start: 34.785, blend: 12.649, shape: ellipse, radii: [56.921, 15.811]}
  - {start: 82.219, blend: 9.487, shape: circle, radius: 31.623}
walls:
  - {center: [325.715, 42.691], size: [31.623, 41.11]}
  - {center: [325.715, -42.691], size: [31.623, 41.11]}
simulation:
  timestep: 0.002
  control_period: 0.01
  duration: 98.031
  sample_period: 0.1  # s: 981 kept samples of 1,000 robots
figure_times: [0.0, 31.623, 63.246, 94.868]
expect:
  - inside_fraction >= 0.95 at t=31.623
  - mean_sq_radius >= 0.42 at t=31.623
  - mean_sq_radius <= 0.58 at t=31.623
  - rim_share <= 0.30 at t=31.623
  - empty_circle <= 1.8 at t=31.623
  - empty_area <= 0.05 at t=31.623
  - inside_fraction >= 0.95 at t=63.246
  - mean_sq_radius >= 0.42 at t=63.246
  - mean_sq_radius <= 0.58 at t=63.246
  - rim_share <= 0.30 at t=63.246
  - empty_circle <= 1.8 at t=63.246
  - empty_area <= 0.05 at t=63.246
  - inside_fraction >= 0.95 at t=94.868
  - mean_sq_radius >= 0.42 at t=94.868
  - mean_sq_radius <= 0.58 at t=94.868
  - rim_share <= 0.30 at t=94.868
  - empty_circle <= 1.8 at t=94.868
  - empty_area <= 0.05 at t=94.868
  - robot_wall_contacts == 0 always
  - wall_penetrations == 0 always
  - robot_robot_contacts == 0 after t=15.811
  - min_distance > 0.4 after t=15.811

# narrow_space at 10,000 robots (issue #13): the paper's §4.1 experiment with 100 times the robots.
# README "Narrow space at 10,000 robots" has its runs (seeds 0 and 1, contact: RESULT).
#
# Lengths. Every length of narrow_space times k = sqrt(10,000 / 100) = 10 (start area, circle,
# ellipse, walls, gap), so the density (robots per m^2) is the paper's and the robots themselves
# (radius, mass, force limit) are unchanged. The controller is the same (no controller section):
# its adaptive detection range follows the density, which does not change.
#
# Times. Travel scales like the lengths: the law bounds how fast a robot may correct its shape
# (controller.shape_speed_max, 2 m/s), so the circle forms by t = 100 s (robots start up to
# 280 m from the centre, 180 m outside the 100 m circle: 90 s at 2 m/s) and the blends take 40 s
# and 30 s (the rim moves 50 m at 1.25 m/s, the paper's 5 m in 4 s). Filling the room a shape
# change opens does not scale like that: inside its region a robot moves relative to the
# formation only by its APF, about one spacing, so the room fills as a pressure diffuses. Measured
# on saved runs (README), the ellipse's largest empty circle stayed under 1.8 spacings from
# 0.2-0.4 s after the ellipse was complete at 100 robots (seeds 0-4), 5.6-6.1 s at 1,000 (seeds
# 0, 1) and about 110 s at 10,000 (seed 0): x 19 for each x 3.16 in width, faster than width^2.
# The returned circle at 10,000 held every coverage bound from 40 s after it was complete. With
# every time x 10 (docs/narrow_space_10k_x10.yaml) the ellipse was checked 50 s after it formed
# and 3 of 22 checks failed. So this file holds each shape 1.4-1.5 times that before checking
# it: the walls stand 500 m (100 s at the reference's 5 m/s) farther on than x 10, the ellipse is
# checked in the gap 150 s after it is complete, and the returned circle 60 s after. The checks
# are narrow_space's, bound for bound.
#
# It keeps a sample every 0.25 s (simulation.sample_period): every control step of 10,000 robots
# for 460 s would need 46 GB.
description: "narrow_space at 10,000 robots: every length x 10, the paper's density and speeds, each shape held until it fills"
seed: 0
robots:
  count: 10000
  radius: 0.2        # m, unchanged: the density scales, not the robots
  mass: 1.0          # kg
  force_limit: 30.0  # N per axis
initial:
  center: [0.0, 0.0]
  size: [400.0, 400.0]  # m, 40 m x 10
  speed_max: 4.0        # m/s per axis, the robots' own start speeds
  min_separation: 0.6   # m, a robot spacing: unchanged
reference:
  position: [0.0, 0.0]
  velocity: [5.0, 0.0]  # m/s: 10 times the distance in 10 times the time
regions:
  - {start: 0.0, shape: circle, radius: 100.0}
  - {start: 110.0, blend: 40.0, shape: ellipse, radii: [180.0, 50.0]}   # complete by t = 150 s
  - {start: 360.0, blend: 30.0, shape: circle, radius: 100.0}          # after the rear leaves the gap
walls:
  # x in [1480, 1580] m: narrow_space's walls x 10 and 500 m (100 s at 5 m/s) farther on. The
  # gap is |y| < 70 m (the circle's 200 m diameter does not fit, the ellipse's 100 m does). The
  # ellipse is complete at t = 150 s, its front reaches the walls at t = 260 s, and its rear
  # (p_r - 180 m) leaves them at t = 352 s.
  - {center: [1530.0, 135.0], size: [100.0, 130.0]}
  - {center: [1530.0, -135.0], size: [100.0, 130.0]}
simulation:
  timestep: 0.002       # s, unchanged: the robots' dynamics are the same
  control_period: 0.01  # s
  duration: 460.0       # s
  sample_period: 0.25   # s: 1,841 kept samples of 10,000 robots (every control step: 46,001, 46 GB)
figure_times: [0.0, 100.0, 300.0, 450.0]
# narrow_space's checks at 10 times its check times, with the same bounds: a filled circle,
# ellipse and circle, no robot in a wall, no two robots touching once formed.
expect:
  - inside_fraction >= 0.95 at t=100
  - mean_sq_radius >= 0.42 at t=100
  - mean_sq_radius <= 0.58 at t=100
  - rim_share <= 0.30 at t=100
  - empty_circle <= 1.8 at t=100
  - empty_area <= 0.05 at t=100
  - inside_fraction >= 0.95 at t=300
  - mean_sq_radius >= 0.42 at t=300
  - mean_sq_radius <= 0.58 at t=300
  - rim_share <= 0.30 at t=300
  - empty_circle <= 1.8 at t=300
  - empty_area <= 0.05 at t=300
  - inside_fraction >= 0.95 at t=450
  - mean_sq_radius >= 0.42 at t=450
  - mean_sq_radius <= 0.58 at t=450
  - rim_share <= 0.30 at t=450
  - empty_circle <= 1.8 at t=450
  - empty_area <= 0.05 at t=450
  - robot_wall_contacts == 0 always
  - wall_penetrations == 0 always
  - robot_robot_contacts == 0 after t=50
  - min_distance > 0.4 after t=50

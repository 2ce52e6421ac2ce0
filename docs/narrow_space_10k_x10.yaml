# NOT SHIPPED (not in scenarios/): narrow_space at 10,000 robots with every length AND every time
# x 10, issue #13's first design, kept so that the README's runs of it can be repeated. Run to its
# end it fails 3 of its 22 checks (README "Narrow space at 10,000 robots"; seed 0, contact, 19 min
# of CPU):
#   - empty_circle 2.17 and 2.15 spacings at t = 200 and 300 s: room the shape changes opened and
#     the formation has not yet filled (the ellipse's rear tip at t = 200 s, the circle's top and
#     bottom rim at t = 300 s, a fifth to two fifths of the mean density there);
#   - mean_sq_radius 0.5802 at t = 300 s (<= 0.58), the same rim;
#   - everything else holds: inside 1.00 / 1.00 / 0.967, rim share 0.22 / 0.16 / 0.29, empty
#     area <= 0.0006, no robot in or against a wall, and no two robots touching (min distance
#     0.473 m after t = 50 s; two pairs touched before the yield clearance of README "One law").
# The shipped scenarios/narrow_space_10k.yaml is this file with each shape held longer before its
# check, as the measured fill times ask: filling new room does not scale with the lengths.
#
# It keeps a sample every 0.2 s (simulation.sample_period): every control step of 10,000 robots
# for 310 s would need 31 GB.
#
# It is narrow_space (100 robots) with every length scaled by
# k = sqrt(10,000 / 100) = 10, so the density (robots per m^2) is the paper's and the robots
# themselves (radius, mass, force limit) are unchanged. The controller is the same (no controller
# section): its adaptive detection range follows the density, which does not change.
#
# Time. A formation 10 times wider has 10 times as far to go, and the law bounds how fast a robot
# may correct its shape (controller.shape_speed_max, 2 m/s), so the shape changes take 10 times as
# long: the circle forms by t = 100 s (robots start up to 280 m from the centre, 180 m outside the
# 100 m circle: 90 s at 2 m/s), the ellipse blends over 40 s (the rim moves 50 m inward at
# 1.25 m/s, the paper's 5 m in 4 s) and the circle returns over 30 s. Every time is therefore
# scaled by 10 too, and the reference keeps the paper's 5 m/s (distances x 10 in times x 10).
# The start speeds (4 m/s) are the robots', not the formation's: unchanged.
description: "narrow_space at 10,000 robots: every length and time x 10, the paper's density and speeds"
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
  - {start: 260.0, blend: 30.0, shape: circle, radius: 100.0}          # after the rear leaves the gap
walls:
  # x in [980, 1080] m; the gap is |y| < 70 m (the circle's 200 m diameter does not fit, the
  # ellipse's 100 m does). The ellipse is complete (front at x = 930 m) before the front reaches
  # the walls, and its rear (p_r - 180 m) leaves them at t = 252 s.
  - {center: [1030.0, 135.0], size: [100.0, 130.0]}
  - {center: [1030.0, -135.0], size: [100.0, 130.0]}
simulation:
  timestep: 0.002       # s, unchanged: the robots' dynamics are the same
  control_period: 0.01  # s
  duration: 310.0       # s, 31 s x 10
  sample_period: 0.2    # s: 1,551 kept samples of 10,000 robots (every control step: 31,001, 31 GB)
figure_times: [0.0, 100.0, 200.0, 300.0]
# narrow_space's checks at 10 times its check times, with the same bounds: a filled circle,
# ellipse and circle, no robot in a wall, no two robots touching once formed.
expect:
  - inside_fraction >= 0.95 at t=100
  - mean_sq_radius >= 0.42 at t=100
  - mean_sq_radius <= 0.58 at t=100
  - rim_share <= 0.30 at t=100
  - empty_circle <= 1.8 at t=100
  - empty_area <= 0.05 at t=100
  - inside_fraction >= 0.95 at t=200
  - mean_sq_radius >= 0.42 at t=200
  - mean_sq_radius <= 0.58 at t=200
  - rim_share <= 0.30 at t=200
  - empty_circle <= 1.8 at t=200
  - empty_area <= 0.05 at t=200
  - inside_fraction >= 0.95 at t=300
  - mean_sq_radius >= 0.42 at t=300
  - mean_sq_radius <= 0.58 at t=300
  - rim_share <= 0.30 at t=300
  - empty_circle <= 1.8 at t=300
  - empty_area <= 0.05 at t=300
  - robot_wall_contacts == 0 always
  - wall_penetrations == 0 always
  - robot_robot_contacts == 0 after t=50
  - min_distance > 0.4 after t=50

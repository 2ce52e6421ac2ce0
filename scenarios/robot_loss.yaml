# Paper §4.2 (Figure 2): the swarm of §4.1 forms its circle; at t = 20 s two thirds of the robots
# fail. The survivors are not told: each notices only that it senses fewer robots, and its adaptive
# detection range (the one law's range_mode: adaptive) grows until the survivors fill the whole
# circle again. Compare with the fixed range: --set controller.range_mode=fixed. Inert failures
# (bodies stay in the way): --set events.0.fail.mode=inert. Less residual motion (README "The
# taper"): --set controller.apf_taper=0.2 --set controller.range_factor=1.3.
description: "Lan et al. 2018, §4.2: two thirds of the robots fail; the rest refill the circle"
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
events:
  - fail: {time: 20.0, fraction: 0.6667, mode: vanish}   # 67 of 100, drawn from the seed
simulation:
  timestep: 0.002       # s
  control_period: 0.01  # s
  duration: 31.0        # s
figure_times: [0.0, 10.0, 20.0, 30.0]  # the paper's Figure 2 (a)-(d)
# The survivors reconstruct a filled circle (Figure 2(d)); bounds: README "Coverage"
expect:
  - inside_fraction >= 0.95 at t=30
  - mean_sq_radius >= 0.42 at t=30
  - mean_sq_radius <= 0.58 at t=30
  - rim_share <= 0.30 at t=30
  - empty_circle <= 1.8 at t=30
  - empty_area <= 0.05 at t=30
  - inside_fraction >= 1.0 at end   # no survivor trapped outside (inert bodies in the way)

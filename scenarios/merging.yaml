# Paper §4.3 (Figure 3): group A (80 robots, red) forms a circle of radius 10 m moving at
# (5, -0.1) m/s, group B (20 robots, blue) a circle of radius 5 m moving at (5, 0.13) m/s. B starts
# 20 m below A, so the relative velocity (0, 0.23) m/s closes the 5 m gap between the circles at
# t = 5 / 0.23 = 21.74 s, when the regions touch and both switch to one circle of radius 5 sqrt(5) m
# (equal area, so equal density) moving at (5, 0) m/s. The merged circle starts at the area-weighted
# centre of the two (4/5 of the way towards A's centre) and the switch is blended over 10 s: B's
# reference crosses 12 m, and shorter blends (4 s: 4.5 m/s, 6 s: 3 m/s peak across the motion)
# drove B's robots to speeds where the paper's f_i ~ v_y^3 outgrew the actuators (3 of 10 seeds
# diverged with 6 s). B starts at up to 3 m/s per axis (4 m/s: seed 9 diverged within 1.3 s). The
# controller is the one law of every paper scenario (ControllerParams' defaults; README "One law").
description: "Lan et al. 2018, §4.3: two moving formations merge into one of equal density"
seed: 0
robots: {count: 100, radius: 0.2, mass: 1.0, force_limit: 30.0}
groups:
  - name: A
    count: 80
    color: [0.85, 0.25, 0.2]
    initial: {center: [0.0, 2.0], size: [36.0, 28.0], speed_max: 4.0, min_separation: 0.6}
    reference: {position: [0.0, 0.0], velocity: [5.0, -0.1]}
    regions: [{start: 0.0, shape: circle, radius: 10.0}]
  - name: B
    count: 20
    color: [0.2, 0.35, 0.85]
    initial: {center: [0.0, -24.0], size: [16.0, 12.0], speed_max: 3.0, min_separation: 0.6}
    reference: {position: [0.0, -20.0], velocity: [5.0, 0.13]}
    regions: [{start: 0.0, shape: circle, radius: 5.0}]
events:
  - merge: {groups: [A, B], trigger: touch, radius: 0.0, velocity: [5.0, 0.0], blend: 10.0}
simulation: {timestep: 0.002, control_period: 0.01, duration: 33.0}
figure_times: [0.0, 10.0, 21.7, 32.0]  # the paper's Figure 3 (a)-(d)
# Before the merge each group fills its own circle; at the end the merged circle is filled, B's
# robots as dense as A's, and the merged swarm as dense as the groups were (bounds: README "Coverage")
expect:
  - inside_fraction >= 0.95 at t=20
  - mean_sq_radius >= 0.42 at t=20
  - mean_sq_radius <= 0.58 at t=20
  - rim_share <= 0.30 at t=20
  - empty_circle <= 1.8 at t=20
  - empty_area <= 0.05 at t=20
  - inside_fraction >= 0.95 at end
  - mean_sq_radius >= 0.42 at end
  - mean_sq_radius <= 0.58 at end
  - rim_share <= 0.30 at end
  - empty_circle <= 1.8 at end
  - empty_area <= 0.05 at end
  - density_ratio >= 0.8 at end                # B's median local density over A's
  - density_ratio <= 1.2 at end
  - merge_density_change >= -0.15 at end
  - merge_density_change <= 0.15 at end
  - merge_sensed_time >= 20.7 at end           # the groups meet at the paper's 21.7 s
  - merge_sensed_time <= 22.7 at end
  - robot_robot_contacts == 0 after t=21.7

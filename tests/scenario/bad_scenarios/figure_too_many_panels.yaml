robots: {count: 6, radius: 0.2}
initial: {size: [12.0, 12.0], speed_max: 1.0, min_separation: 1.0}
reference: {velocity: [1.0, 0.0]}
regions:
  - {start: 0.0, shape: circle, radius: 3.0}
simulation: {duration: 5.0}
figure_times: [0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 2.75, 3.0, 3.25, 3.5, 3.75, 4.0]

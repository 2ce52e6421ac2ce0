robots: {count: 6, radius: 0.2, force_limit: 30.0}
initial: {size: [12.0, 12.0], speed_max: 1.0, min_separation: 1.0}
reference: {velocity: [0.0, 7.0]}
regions:
  - {start: 0.0, shape: circle, radius: 3.0}
simulation: {duration: 5.0}

robots: {count: 10000, radius: 0.2}
initial: {size: [400.0, 400.0], speed_max: 1.0}
regions:
  - {start: 0.0, shape: circle, radius: 100.0}
simulation: {duration: 300.0}

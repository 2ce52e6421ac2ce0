robots: {count: 10000, radius: 0.2}
initial: {size: [400.0, 400.0], speed_max: 1.0}
regions:
  - {start: 0.0, shape: circle, radius: 100.0}
controller: {detection_range: 1.0e+5}
simulation: {duration: 1.0}

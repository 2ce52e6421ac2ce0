robots: {count: 6}
groups:
  - {name: a, count: 1000000000000000000000000000000}
simulation: {duration: 5.0}

robots: {count: 12}
groups:
  - {name: a, count: 6, initial: {center: [-20.0, 0.0], size: [12.0, 12.0]}, regions: [{shape: circle, radius: 3.0}]}
  - {name: b, count: 6, initial: {center: [20.0, 0.0], size: [12.0, 12.0]}, regions: [{shape: circle, radius: 3.0}]}
events:
  - merge: {groups: [a, b], trigger: time, time: 1.0, radius: -1.0}
simulation: {duration: 5.0}

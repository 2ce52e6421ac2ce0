robots: {count: 4}
controller:
  apf_yield_clearance: -0.4

robots: {count: 4}
controller:
  apf_taper: 1.5

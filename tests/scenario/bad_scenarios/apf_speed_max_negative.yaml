robots: {count: 4}
controller:
  apf_mode: velocity
  apf_speed_max: -1.0

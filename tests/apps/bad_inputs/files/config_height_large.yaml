terrain:
  height_min: -0.3
  height_max: 0.1

terrain:
  height: {min: -0.1, max: 0.1}
  floor: -0.5

terrain:
  height: {min: 0.1, max: -0.1}

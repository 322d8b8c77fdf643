terrain:
  height: {min: -0.1, max: 0.1}
  drift_max: 0.05

terrain: {step_min: 0.6, step_max: 0.4}

failure: {normal_min: 0.05}

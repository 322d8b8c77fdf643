simulation: {control_period: 0}

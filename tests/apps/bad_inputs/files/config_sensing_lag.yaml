sensing: {actuator: {lag: 0.0002}}

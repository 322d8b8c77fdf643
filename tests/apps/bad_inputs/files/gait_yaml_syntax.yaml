format: rcbf-gait-1
bezier: {degree: 5

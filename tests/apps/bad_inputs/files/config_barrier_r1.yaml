barriers: {R1: -0.5}

plant: {kind: mujoco}
uncertainty:
  contact:
    time_constant: {min: 0.002, max: 0.02}
    damping_ratio: {min: 0.5, max: 2}
    friction: 0.9
    foot_radius: {min: 0.01, max: 0.03}

sensing:
  encoders: {counts: 16384, noise: 0.0001}
  torso: {noise_deg: 0.2, bias_deg: 0.5}
  velocity: {estimate: true, method: observer, filter: 0.005, bandwidth: 100, predict: true}
  delay: 1
  actuator: {lag: 0.003, gain: 0.05}
  perception: {x: 0.02, z: 0.01}

# Sensing scenario "sensing-all": the sensing scenario and the perception scenario together, with a load of
# 0-20 kg anywhere on the torso and 10 % link errors (the stress scenario "all"'s set, config/scenarios/all.yaml).
base: ../scenarios/all.yaml
sensing:
  encoders: {counts: 16384, noise: 0}
  torso: {noise_deg: 0.2, bias_deg: 0.5}
  velocity: {estimate: true, filter: 0.005}
  delay: 1
  actuator: {lag: 0.003, gain: 0.05}
  perception: {x: 0.02, z: 0.01}

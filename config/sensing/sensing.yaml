# Sensing scenario "sensing": what a real robot's controller sees and what reaches its joints (docs/sensing.md), on
# the paper's load set and terrain. Declared levels: 14-bit joint encoders (2^14 counts per revolution), an IMU
# torso angle with 0.2 deg RMS noise and a bias up to 0.5 deg per run, rates from the filtered difference of the
# read angles (time constant 5 ms), the torque of a sample applied one sample later, a 3 ms first-order motor
# lag and +-5 % motor gain errors.
base: ../experiment.yaml
sensing:
  encoders: {counts: 16384, noise: 0}
  torso: {noise_deg: 0.2, bias_deg: 0.5}
  velocity: {estimate: true, filter: 0.005}
  delay: 1
  actuator: {lag: 0.003, gain: 0.05}

# The sensing-all scenario with the observer and the IMU's bias estimated at the touch-downs
# (sensing-observer-bias.yaml).
base: sensing-all.yaml
sensing:
  velocity: {estimate: true, method: observer, bandwidth: 100, bias: true}

# The sensing scenario with the observer (sensing-observer.yaml) and the IMU's bias estimated at every touch-down
# from both feet being on their stones (docs/sensing.md "The IMU's bias at the touch-downs").
base: sensing-observer.yaml
sensing:
  velocity: {estimate: true, method: observer, bandwidth: 100, bias: true}

# The sensing-all scenario (sensing-all.yaml) with the controller's state from the model-based observer
# (sensing-observer.yaml).
base: sensing-all.yaml
sensing:
  velocity: {estimate: true, method: observer, bandwidth: 100}

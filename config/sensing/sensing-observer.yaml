# The sensing scenario (sensing.yaml) with the controller's state from the model-based observer instead of the
# filtered difference (docs/sensing.md "The observer"): the nominal model's prediction over each held interval,
# corrected by the read angles with the gains of a critically damped error of bandwidth 100 rad/s (chosen on
# campaign seed 11, not on the reported seeds 1-3).
base: sensing.yaml
sensing:
  velocity: {estimate: true, method: observer, bandwidth: 100}

# The measurement-robust controller on the sensing scenario (docs/sensing.md "Measurement-robust rows"): the
# observer (sensing-observer.yaml) and the robust controller's bounds fitted with the sensing model in the loop
# (config/bounds_sensing.yaml: the contact rows' Delta_1, Delta_2 cover the estimation, delay, lag and gain errors).
base: sensing-observer.yaml
bounds: config/bounds_sensing.yaml

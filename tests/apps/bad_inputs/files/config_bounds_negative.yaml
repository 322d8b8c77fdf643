bounds: bounds_negative.yaml

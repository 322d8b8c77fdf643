bounds: bounds_format.yaml

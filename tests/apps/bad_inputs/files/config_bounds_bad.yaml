bounds: bounds_missing_key.yaml

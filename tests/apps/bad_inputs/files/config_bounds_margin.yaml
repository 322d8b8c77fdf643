bounds: bounds_margin.yaml

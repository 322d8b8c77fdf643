bounds: bounds_short_row.yaml

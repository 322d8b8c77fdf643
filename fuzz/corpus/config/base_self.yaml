base: cycle.yaml

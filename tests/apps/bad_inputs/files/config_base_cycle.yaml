base: config_base_cycle.yaml

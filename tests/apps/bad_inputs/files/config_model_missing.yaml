model: models/nowhere.yaml

gaits: [gaits/nowhere.yaml]

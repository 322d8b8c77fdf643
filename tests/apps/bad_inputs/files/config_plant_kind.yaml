plant: {kind: water}

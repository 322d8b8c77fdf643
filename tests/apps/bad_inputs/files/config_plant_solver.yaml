plant: {solver: magic}

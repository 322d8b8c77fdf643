load: {min: 15, max: 5}

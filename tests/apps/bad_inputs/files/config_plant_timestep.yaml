plant: {timestep: -1}

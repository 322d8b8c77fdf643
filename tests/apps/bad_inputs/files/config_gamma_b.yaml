controller: {gamma_b: 0}

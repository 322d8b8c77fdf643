controller: {gamma_b: -1}

base: [a, b]

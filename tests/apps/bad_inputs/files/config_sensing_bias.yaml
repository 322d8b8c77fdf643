sensing: {velocity: {bias: true}}

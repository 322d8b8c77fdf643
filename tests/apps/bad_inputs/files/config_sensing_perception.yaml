sensing: {perception: {x: -0.02}}

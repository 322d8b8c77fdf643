name: r
gravity: [9.81

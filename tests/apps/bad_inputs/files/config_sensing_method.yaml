sensing: {velocity: {method: kalman}}

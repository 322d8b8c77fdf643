uncertainty: {load_position: {min: 0.5, max: 0.2}}

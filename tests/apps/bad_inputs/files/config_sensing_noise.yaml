sensing: {torso: {noise_deg: -0.2}}

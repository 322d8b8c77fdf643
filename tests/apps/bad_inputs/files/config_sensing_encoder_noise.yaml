sensing: {encoders: {noise: -1e-4}}

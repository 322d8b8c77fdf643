sensing: {encoders: {counts: 16384, resolution: 2}}

terrain: {kind: ramps}

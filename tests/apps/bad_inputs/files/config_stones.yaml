terrain: {stones: 0}

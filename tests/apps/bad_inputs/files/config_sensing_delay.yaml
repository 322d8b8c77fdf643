sensing: {delay: 11}

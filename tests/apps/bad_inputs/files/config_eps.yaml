controller: {eps: 2}

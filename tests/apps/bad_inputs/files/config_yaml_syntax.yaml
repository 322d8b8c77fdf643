controller: {eps: 0.1

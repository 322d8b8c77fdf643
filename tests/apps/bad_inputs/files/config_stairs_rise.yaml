uncertainty:
  terrain:
    kind: stairs
    rise: 0.3

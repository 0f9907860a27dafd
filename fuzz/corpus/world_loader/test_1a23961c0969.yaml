robots:
  - {name: a, start: [0, 0], goal: [2, 1]}

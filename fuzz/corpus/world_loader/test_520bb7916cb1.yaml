robots:
  - {name: A, start: [0, 
}
grid: {cell_size: 0.25}
robots:
  - {name: a, start: [0, 0], goal: [7, 7]}

}
grid: {width: 8, height: 8}
robots:
  - {name: a, start: [0, 0], goal: [7, 7]}

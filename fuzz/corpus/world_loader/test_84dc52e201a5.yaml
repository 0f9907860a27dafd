}
grid: {width: 8, height: 21}
robots:
  - {name: Jay, start: [0, 0], goal: [7, 7]}

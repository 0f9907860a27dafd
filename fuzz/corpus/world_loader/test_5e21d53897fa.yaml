grid: {width: 21, height: 21}
robots:
  - {name: Jay, start: [0, 0], goal: [20, 20], 
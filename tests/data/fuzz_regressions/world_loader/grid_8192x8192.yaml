grid: {width: 8192, height: 8192}
robots:
  - {name: a, start: [0, 0], goal: [1, 1]}

grid: {width: 3, height: 2}
terrain: {elevation: [[0, 0.1, 0.2], [1, 1.5, -2]]}
robots:
  - {name: a, start: [0, 0], goal: [2, 1]}

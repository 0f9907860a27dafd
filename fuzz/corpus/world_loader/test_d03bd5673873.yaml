}
terrain: {elevation: [[0, 1], [1, high]]}
robots:
  - {name: Jay, start: [0, 0], goal: [1, 1]}

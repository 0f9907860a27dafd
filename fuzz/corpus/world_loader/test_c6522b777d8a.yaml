map: {movingai: maps/m.map}
obstacles:
  - {cells: [[0, 1]]}
robots:
  - {name: a, start: [0, 0], goal: [3, 2]}

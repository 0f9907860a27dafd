}
robots:
  - {name: Jay, start: [1, 1], goal: [2, 2]}

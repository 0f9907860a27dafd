name: bad
grid: {width: 21, height: 21}
robots:
  - {name: A, start: [0, 0], goal: [25, 3]}

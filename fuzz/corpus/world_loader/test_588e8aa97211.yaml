grid: {width: 4, height: 4}
robots:
  - {name: a, color: Blue, start: [0, 0], goal: [3, 3]}
  - {name: b, color: "#00aAfF", start: [1, 0], goal: [2, 3]}
  - {name: c, start: [2, 0], goal: [1, 3]}

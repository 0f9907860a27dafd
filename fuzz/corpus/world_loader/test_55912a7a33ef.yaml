grid: {width: 21, height: 21}
robots:
  - {name: Jay, start: [0, 0], goal: [20, 20], line_of_sight: false}
  - {name: Stella, start: [20, 0], goal: [0, 20], line_of_sight: true}
  - {name: Kim, start: [5, 0], goal: [5, 20], line_of_sight: FALSE}

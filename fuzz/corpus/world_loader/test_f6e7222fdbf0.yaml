name: tiny
grid: {width: 7, height: 7}
robots:
  - {name: Jay, start: [0, 0], goal: [6, 6], speed: 1.4142135623730951}
  - {name: Stella, start: [6, 0], goal: [0, 6], speed: 1.4142135623730951}

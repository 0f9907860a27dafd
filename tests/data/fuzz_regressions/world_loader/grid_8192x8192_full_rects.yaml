grid: {width: 8192, height: 8192}
obstacles:
  - {rect: [0, 0, 8191, 8191]}
  - {rect: [0, 0, 8191, 8191]}
  - {rect: [0, 0, 8191, 8191]}
robots:
  - {name: a, start: [0, 0], goal: [1, 1]}

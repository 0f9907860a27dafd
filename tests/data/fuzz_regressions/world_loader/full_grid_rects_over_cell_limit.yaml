grid: {width: 2048, height: 2048}
obstacles:
  - {rect: [0, 0, 2047, 1099]}
hidden_obstacles:
  - {rect: [0, 0, 2047, 1099]}
robots:
  - {name: a, start: [0, 2000], goal: [1, 2001]}

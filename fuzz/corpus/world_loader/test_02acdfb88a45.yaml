grid: [21, 21]
robots:
  - 
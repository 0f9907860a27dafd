grid: {width: 9000, height: 21}
robots:
  - 
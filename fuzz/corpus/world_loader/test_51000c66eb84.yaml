grid: {width: 0, height: 21}
robots:
  - 
grid: {width: 21, height: 21}
robots:
  - 
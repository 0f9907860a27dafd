grid: {width: 20.5, height: 21}
robots:
  - 
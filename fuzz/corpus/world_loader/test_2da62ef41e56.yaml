grid: {width: 21}
robots:
  - 
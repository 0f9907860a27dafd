grid: {width: 21, height: 21, cellsize: 2}
robots:
  - 
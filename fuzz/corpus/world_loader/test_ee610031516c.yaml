grid: {width: 21, height: 21, cell_size: 0}
robots:
  - 
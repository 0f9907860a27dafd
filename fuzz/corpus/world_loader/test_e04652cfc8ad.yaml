grid: {width: 3, height: 2, cell_size: 0.5}

# Report figure 1: the simple map. Jay (red) and Stella (green) stand on the bottom corners;
# their goals, drawn as larger cubes, are the opposite top corners.
# Speed sqrt(2) cells/s makes one diagonal step take 1 s, the report's unit of time.
name: showcase
grid: {width: 21, height: 21, cell_size: 1.0}
robots:
  - {name: Jay, color: red, start: [0, 0], goal: [20, 20], speed: 1.4142135623730951}
  - {name: Stella, color: green, start: [20, 0], goal: [0, 20], speed: 1.4142135623730951}
render: {width: 800, height: 800, fps: 10, view: perspective}

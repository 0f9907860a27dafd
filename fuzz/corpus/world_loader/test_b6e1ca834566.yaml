name: crossing
grid: {width: 21, height: 15, cell_size: 0.5}
robots:
  - {name: Jay, color: "#FF8000", start: [0, 0], goal: [20, 14], speed: 2.5, size: 0.6,
     priority: 3, sensor_range: 4.5}
weights: {distance: 2, slope: 0.5, obstacle: 1.5, obstacle_radius: 3, turn: 0.25}
coordination: {obstacle: 4, distance: 2, idle: 0.5, giveway: 1, safety_margin: 0.2}
sim: {dt: 0.01, max_time: 60}
render: {width: 640, height: 480, fps: 25, view: top}

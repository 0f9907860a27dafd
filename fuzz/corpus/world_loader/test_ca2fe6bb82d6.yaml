name: m
grid: {width: 21, height: 21, cell_size: 1.0}
obstacles:
  - {rect: [9, 4, 11, 6], color: pink}
  - {cells: [[3, 3], [3, 4]]}
hidden_obstacles:
  - {rect: [14, 12, 15, 13], color: purple}
events:
  - {at: 4.0, drop: {rect: [12, 12, 13, 13], color: "#aa00ff"}}
robots:
  - {name: Jay, color: red, start: [0, 0], goal: [20, 20], speed: 1.0}
  - name: Stella
    start: [20, 0]
    goal: [0, 20]
weights: {distance: 1.0, slope: 0.0, obstacle: 0.0, obstacle_radius: 2, turn: 0.0}
coordination: {obstacle: 0.0, distance: 1.0, idle: 1.0, giveway: 0.0}
sim: {dt: 0.016666667, max_time: 300}
render: {width: 800, height: 800, view: top}

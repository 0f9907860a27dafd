# Report figures 7-10: the crossing of figures 4-6 with several obstacles in the middle.
# They keep two cells clear of both centre diagonals (diagonal moves need both side cells
# free), so the potential collision at (10,10) stays and Stella waits as in figure 8.
name: crossing_obstacles
grid: {width: 21, height: 21, cell_size: 1.0}
obstacles:
  - {rect: [9, 4, 11, 6], color: pink}      # below the centre, between the starts
  - {rect: [9, 14, 11, 16], color: pink}    # above the centre, between the goals
  - {rect: [4, 9, 5, 11], color: orange}    # left of the centre
  - {cells: [[15, 9], [15, 10], [15, 11], [16, 10]], color: brown}  # right of the centre
robots:
  - {name: Jay, color: red, start: [0, 0], goal: [20, 20], speed: 1.4142135623730951}
  - {name: Stella, color: green, start: [20, 0], goal: [0, 20], speed: 1.4142135623730951}
render: {width: 800, height: 800, fps: 10, view: perspective}
# regression expectations (`fleet run --check`): as crossing, round the obstacles
expect:
  status: ok
  all_arrive: true
  max_makespan: 21.1
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0

# Issue 6: two robots meet head-on in a one-cell corridor (row y = 2). Waiting cannot help
# (each one's goal is the other's start), so the one that gives way — equal priorities, so
# the higher id, Ben — raises the cost of Ana's path cells in his own D* (MODIFY-COST),
# repairs, and takes the loop above the corridor (x = 5..9, y = 3..4): 4 cells longer, and
# the two pass without waiting.
name: corridor_swap
grid: {width: 15, height: 5, cell_size: 1.0}
obstacles:
  - {rect: [0, 0, 14, 1], color: gray}
  - {rect: [0, 3, 4, 4], color: gray}
  - {rect: [6, 3, 8, 3], color: gray}
  - {rect: [10, 3, 14, 4], color: gray}
robots:
  - {name: Ana, color: red, start: [0, 2], goal: [14, 2]}
  - {name: Ben, color: blue, start: [14, 2], goal: [0, 2]}
render: {width: 800, height: 400, fps: 10, view: top}
expect:
  status: ok
  all_arrive: true
  max_makespan: 20.0
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0

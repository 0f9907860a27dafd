# Issue 12: two robots head-on in a one-cell corridor (row y = 1) with a one-cell side pocket
# halfway, at (7, 2). Waiting alone deadlocks (each one's goal is the other's start); planned
# in space-time, one steps into the pocket, lets the other pass, and steps out again.
name: pocket
grid: {width: 15, height: 3, cell_size: 1.0}
obstacles:
  - {rect: [0, 0, 14, 0], color: gray}
  - {rect: [0, 2, 6, 2], color: gray}
  - {rect: [8, 2, 14, 2], color: gray}
robots:
  - {name: Ana, color: red, start: [0, 1], goal: [14, 1]}
  - {name: Ben, color: blue, start: [14, 1], goal: [0, 1]}
render: {width: 800, height: 240, fps: 10, view: top}
expect:
  status: ok
  all_arrive: true
  max_makespan: 30.0
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0

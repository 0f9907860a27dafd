# Issue 6: unresolvable. Ana is at the closed end of a one-cell dead-end corridor and wants
# out; Ben is between her and the exit and wants further in. Neither waiting nor a detour
# lets them pass: both halt where they are and the run ends at once with status deadlock,
# naming them — no hang, no collision.
name: dead_end
grid: {width: 13, height: 5, cell_size: 1.0}
obstacles:
  - {rect: [0, 0, 8, 1], color: gray}
  - {rect: [0, 3, 8, 4], color: gray}
robots:
  - {name: Ana, color: red, start: [0, 2], goal: [11, 2]}
  - {name: Ben, color: blue, start: [5, 2], goal: [1, 2]}
render: {width: 800, height: 400, fps: 10, view: top}
expect:
  status: deadlock
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0

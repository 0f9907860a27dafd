# Issue 6, made truly unsolvable in issue 12: a one-cell corridor closed at both ends (the
# earlier version opened onto a room, and space-time planning found the way out: Ben backs
# out, lets Ana pass, goes in). Ana at the west end wants the east end; Ben is between her
# and it and wants further west. No plan exists (robots cannot pass in one cell): the
# complete fallback's search is exhausted, both halt where they are, and the run ends at once
# with status deadlock, naming them and the reason — no hang, no collision.
name: dead_end
grid: {width: 9, height: 5, cell_size: 1.0}
obstacles:
  - {rect: [0, 0, 8, 1], color: gray}
  - {rect: [0, 3, 8, 4], color: gray}
robots:
  - {name: Ana, color: red, start: [0, 2], goal: [8, 2]}
  - {name: Ben, color: blue, start: [5, 2], goal: [1, 2]}
render: {width: 800, height: 400, fps: 10, view: top}
expect:
  status: deadlock
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0

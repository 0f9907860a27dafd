# Issue 12: four robots swap the diagonal corners of an empty 20 x 20 floor. Their straight
# diagonals all cross at the centre, so waiting alone cannot order them without long halts:
# the team is planned in space-time (SIPP per robot, prioritised), and every robot arrives
# without touching another.
name: corner_swap
grid: {width: 20, height: 20, cell_size: 1.0}
robots:
  - {name: Ana, color: red, start: [0, 0], goal: [19, 19]}
  - {name: Ben, color: blue, start: [19, 19], goal: [0, 0]}
  - {name: Cai, color: green, start: [19, 0], goal: [0, 19]}
  - {name: Dee, color: orange, start: [0, 19], goal: [19, 0]}
render: {width: 600, height: 600, fps: 10, view: top}
expect:
  status: ok
  all_arrive: true
  max_makespan: 40.0
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0

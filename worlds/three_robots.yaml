# The report's unfinished section 5(5): three robots through the same centre, a 3-D
# coordination diagram. Jay and Stella cross as in figures 4-6; Mira (blue) drives straight up
# the middle at 1 cell/s, so all three reach (10,10) at t = 10.
name: three_robots
grid: {width: 21, height: 21, cell_size: 1.0}
robots:
  - {name: Jay, color: red, start: [0, 0], goal: [20, 20], speed: 1.4142135623730951}
  - {name: Stella, color: green, start: [20, 0], goal: [0, 20], speed: 1.4142135623730951}
  - {name: Mira, color: blue, start: [10, 0], goal: [10, 20], speed: 1.0}
render: {width: 800, height: 800, fps: 10, view: perspective}
# regression expectations (`fleet run --check`): a 3-D diagram; the waits add up to 3 s
expect:
  status: ok
  all_arrive: true
  max_makespan: 22.1
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0
  halts:
    - {robot: Jay, from: [8.5, 9.5], duration: [0.5, 1.5]}
    - {robot: Stella, from: [8.5, 9.5], duration: [1.5, 2.5]}
  arrives:
    - {robot: Mira, before: 20.1}
    - {robot: Jay, before: 21.1}
    - {robot: Stella, before: 22.1}

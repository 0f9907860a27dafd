# Report figures 4-6: Jay and Stella cross. Their diagonals meet at (10,10) at t = 10 (speed
# sqrt(2) cells/s: one diagonal step per second); the coordination diagram (axes: Jay's time,
# Stella's time) makes one of them wait and the collision is avoided.
name: crossing
grid: {width: 21, height: 21, cell_size: 1.0}
robots:
  - {name: Jay, color: red, start: [0, 0], goal: [20, 20], speed: 1.4142135623730951}
  - {name: Stella, color: green, start: [20, 0], goal: [0, 20], speed: 1.4142135623730951}
render: {width: 800, height: 800, fps: 10, view: perspective}
# regression expectations (`fleet run --check`): the coordination diagram makes Stella wait
# one time unit from t = 9 (report figs. 5-6); nobody touches anybody
expect:
  status: ok
  all_arrive: true
  max_makespan: 21.1
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0
  robots:
    Jay: {max_idle_time: 0}
    Stella: {max_idle_time: 1.01}
  halts: [{robot: Stella, from: [8.5, 9.5], duration: [0.5, 1.5]}]
  arrives: [{robot: Jay, before: 20.1}, {robot: Stella, before: 21.1}]

# Report figure 2: single-robot D* in a static world. A pink obstacle sits on Jay's diagonal
# and D* plans around it. The block is off-centre (x 8..11, y 9..12) so exactly one detour,
# below and right of it through cell (12,8), is optimal.
name: single_static
grid: {width: 21, height: 21, cell_size: 1.0}
obstacles:
  - {rect: [8, 9, 11, 12], color: pink}
robots:
  - {name: Jay, color: red, start: [0, 0], goal: [20, 20]}
render: {width: 800, height: 800, fps: 10, view: perspective}
# regression expectations (`fleet run --check`)
expect:
  status: ok
  all_arrive: true
  max_makespan: 31
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0
  robots:
    Jay: {max_idle_time: 0, max_replans: 0}

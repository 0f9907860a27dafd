# Report figure 1: the simple map. Jay (red) and Stella (green) stand on the bottom corners;
# their goals, drawn as larger cubes, are the opposite top corners.
# Jay's speed sqrt(2) cells/s makes one diagonal step take 1 s, the report's unit of time.
name: showcase
grid: {width: 21, height: 21, cell_size: 1.0}
robots:
  - {name: Jay, color: red, start: [0, 0], goal: [20, 20], speed: 1.4142135623730951}
  - {name: Stella, color: green, start: [20, 0], goal: [0, 20]}  # 1 cell/s: no meeting
render: {width: 800, height: 800, fps: 10, view: perspective}
# regression expectations (`fleet run --check`): Jay crosses the centre at t = 10 s, Stella,
# slower, at t = 14.1 s, so they never meet
expect:
  status: ok
  all_arrive: true
  max_makespan: 29
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0
  robots:
    Jay: {max_arrival_time: 20.1, max_idle_time: 0, max_replans: 0}
    Stella: {max_arrival_time: 28.4, max_idle_time: 0, max_replans: 0}

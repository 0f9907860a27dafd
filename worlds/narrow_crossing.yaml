# Issue 6: a long wait replaced by a short detour. Ana drives east along the lower passage
# (row y = 3, 13 cells long); Ben's shortest way west is the same passage, head-on. Waiting
# alone would keep Ben outside the passage until Ana is through (17 s; makespan 36.25 s);
# planned in space-time, Ana takes the upper passage (y = 5), 1.65 cells longer, and nobody
# waits (makespan 21.67 s). `coordination: {strategy: velocity}` shows the long wait.
name: narrow_crossing
grid: {width: 21, height: 11, cell_size: 1.0}
obstacles:
  - {rect: [3, 0, 15, 2], color: gray}
  - {rect: [3, 4, 15, 4], color: gray}
  - {rect: [3, 6, 15, 10], color: gray}
robots:
  - {name: Ana, color: red, start: [0, 3], goal: [20, 3]}
  - {name: Ben, color: blue, start: [18, 1], goal: [1, 1]}
render: {width: 800, height: 480, fps: 10, view: top}
expect:
  status: ok
  all_arrive: true
  max_makespan: 26.0
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0
  robots:
    Ben: {max_idle_time: 2.0}

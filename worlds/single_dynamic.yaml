# Report figure 3: single-robot D* in a dynamic world. As single_static, plus a purple
# obstacle dropped at t = 4 s onto the detour Jay planned (it covers cell (12,8), which every
# optimal path around the pink block passes). It is not in his prior map: he senses it,
# calls MODIFY-COST and replans. The frames draw the path he first planned in green
# (render.old_path_color) and what is left of his current path in red, his colour.
name: single_dynamic
grid: {width: 21, height: 21, cell_size: 1.0}
obstacles:
  - {rect: [8, 9, 11, 12], color: pink}
events:
  - {at: 4.0, drop: {rect: [12, 6, 13, 8], color: purple}}
robots:
  - {name: Jay, color: red, start: [0, 0], goal: [20, 20]}
render: {width: 800, height: 800, fps: 10, view: perspective, old_path_color: green}
# regression expectations (`fleet run --check`): Jay senses the drop and repairs at least once
expect:
  status: ok
  all_arrive: true
  max_makespan: 38
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0
  robots:
    Jay: {min_replans: 1, max_idle_time: 0}
  arrives: {robot: Jay, before: 38}

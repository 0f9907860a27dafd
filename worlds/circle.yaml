# Issue 12: twelve robots on a circle of radius 9 cells round (10, 10), each bound for the
# antipodal point: every straight path crosses every other at the centre. Planned in
# space-time, they arrive without touching.
name: circle
grid: {width: 21, height: 21, cell_size: 1.0}
robots:
  - {name: R00, color: red, start: [19, 10], goal: [1, 10]}
  - {name: R01, color: blue, start: [18, 14], goal: [2, 6]}
  - {name: R02, color: green, start: [14, 18], goal: [5, 2]}
  - {name: R03, color: orange, start: [10, 19], goal: [10, 1]}
  - {name: R04, color: purple, start: [6, 18], goal: [14, 2]}
  - {name: R05, color: cyan, start: [2, 14], goal: [18, 5]}
  - {name: R06, color: magenta, start: [1, 10], goal: [19, 10]}
  - {name: R07, color: brown, start: [2, 6], goal: [18, 14]}
  - {name: R08, color: yellow, start: [5, 2], goal: [14, 18]}
  - {name: R09, color: pink, start: [10, 1], goal: [10, 19]}
  - {name: R10, color: gray, start: [14, 2], goal: [6, 18]}
  - {name: R11, color: black, start: [18, 5], goal: [2, 14]}
render: {width: 600, height: 600, fps: 10, view: top}
expect:
  status: ok
  all_arrive: true
  max_makespan: 60.0
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0

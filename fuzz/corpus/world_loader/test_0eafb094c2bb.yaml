expect:
  status: ok
  all_arrive: true
  max_makespan: 40.0
  robot_robot_contacts: 0
  robot_obstacle_contacts: 2
  robots:
    Stella: {reaches_goal: false}
    Jay: {reaches_goal: true, max_arrival_time: 35.0,
          max_idle_time: 2.0, min_replans: 1, max_replans: 3}

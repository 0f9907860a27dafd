fleet_test(coordination_test
  SOURCES track_test.cpp collision_check_test.cpp coordination_diagram_test.cpp prioritised_test.cpp
          team_coordination_test.cpp deadlock_parking_test.cpp spacetime_planner_test.cpp
          grid_fallback_test.cpp schedule_check_test.cpp local_round_test.cpp
          move_cost_test.cpp timed_path_test.cpp
  DEPS fleet::coordination)

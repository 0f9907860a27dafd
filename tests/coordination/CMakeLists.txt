fleet_test(coordination_test
  SOURCES track_test.cpp collision_check_test.cpp coordination_diagram_test.cpp prioritised_test.cpp
          team_coordination_test.cpp deadlock_parking_test.cpp spacetime_planner_test.cpp
          grid_fallback_test.cpp schedule_check_test.cpp local_round_test.cpp
          move_cost_test.cpp timed_path_test.cpp velocity_profile_test.cpp
          schedule_cost_test.cpp group_coordination_test.cpp reservation_table_test.cpp
          spacetime_team_test.cpp grid_fallback_search_test.cpp grid_fallback_compact_test.cpp
  DEPS fleet::coordination)
# the grid fallback's internals (src/coordination/grid_fallback_search.hpp) are tested directly
target_include_directories(coordination_test PRIVATE ${PROJECT_SOURCE_DIR}/src)

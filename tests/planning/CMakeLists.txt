fleet_test(planning_test
  SOURCES dstar_test.cpp grid_graph_test.cpp grid_planner_test.cpp movingai_oracle_test.cpp
          prior_maps_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/random_map.cpp
  DEPS fleet::planning fleet::world)

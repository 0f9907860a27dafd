fleet_test(sim_test
  SOURCES expectations_test.cpp simulation_test.cpp team_planning_test.cpp
          schedule_recorder_test.cpp run_outputs_test.cpp substep_test.cpp trapped_test.cpp
          step_memory_test.cpp coordination_round_test.cpp footprint_planning_test.cpp
          shared_answers_test.cpp belief_overlay_test.cpp run_world_test.cpp agent_test.cpp
          own_robot_test.cpp team_view_test.cpp coordination_json_test.cpp
  DEPS fleet::sim fleet::world nlohmann_json::nlohmann_json)

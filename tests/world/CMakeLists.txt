fleet_test(world_test
  SOURCES world_loader_test.cpp world_errors_test.cpp color_test.cpp movingai_test.cpp
          world_expect_test.cpp heightmap_test.cpp hills_world_test.cpp
  DEPS fleet::world fleet::render  # render: readGrayPng for the worlds with heightmaps
       fleet::planning)  # hills_world_test plans over worlds/hills.yaml
fleet_test(fuzz_regression_test SOURCES fuzz_regression_test.cpp DEPS fleet::world fleet::render)
fleet_test(hostile_input_test SOURCES hostile_input_test.cpp DEPS fleet::world)
fleet_test(movingai_scenario_test SOURCES movingai_scenario_test.cpp DEPS fleet::world)
fleet_test(random_scenario_test SOURCES random_scenario_test.cpp DEPS fleet::world)
fleet_test(world_limits_test
  SOURCES world_limits_test.cpp input_file_test.cpp text_rules_test.cpp footprint_test.cpp
  DEPS fleet::world)
fleet_test(render_keys_test SOURCES render_keys_test.cpp DEPS fleet::world)
fleet_test(world_overrides_test SOURCES world_overrides_test.cpp DEPS fleet::world)

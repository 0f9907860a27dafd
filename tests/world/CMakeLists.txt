fleet_test(world_test
  SOURCES world_loader_test.cpp world_errors_test.cpp color_test.cpp movingai_test.cpp
          world_expect_test.cpp heightmap_test.cpp hills_world_test.cpp
          fuzz_regression_test.cpp hostile_input_test.cpp movingai_scenario_test.cpp
          random_scenario_test.cpp world_limits_test.cpp input_file_test.cpp
          text_rules_test.cpp footprint_test.cpp render_keys_test.cpp world_overrides_test.cpp
          yaml_reader_test.cpp
  DEPS fleet::world fleet::render  # render: readGrayPng for the worlds with heightmaps
       fleet::planning)  # hills_world_test plans over worlds/hills.yaml
# yaml_reader_test reads the loader's private helpers (src/world/yaml_reader.hpp) directly
target_include_directories(world_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(world_test PRIVATE yaml-cpp)

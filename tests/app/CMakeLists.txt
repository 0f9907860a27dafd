fleet_test(app_test SOURCES fleet_cli_test.cpp DEPS fleet::world nlohmann_json::nlohmann_json)
target_compile_definitions(app_test PRIVATE FLEET_BINARY="$<TARGET_FILE:fleet>")
add_dependencies(app_test fleet)

# every scenario world's `expect:` block, checked end to end by the real binary
set(FLEET_CHECKED_WORLDS showcase single_static single_dynamic crossing crossing_obstacles
                          three_robots warehouse)
list(TRANSFORM FLEET_CHECKED_WORLDS PREPEND ${PROJECT_SOURCE_DIR}/worlds/)
list(TRANSFORM FLEET_CHECKED_WORLDS APPEND .yaml)
add_test(NAME scenario_expectations
         COMMAND fleet run --check --no-frames ${FLEET_CHECKED_WORLDS}
                 --out ${CMAKE_BINARY_DIR}/scenario_runs
                 --junit ${CMAKE_BINARY_DIR}/scenario_runs/junit.xml)

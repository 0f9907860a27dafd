fleet_test(app_test SOURCES run_command_test.cpp sweep_command_test.cpp output_dir_test.cpp
                           plot_scaling_command_test.cpp output_schema_test.cpp
                           check_schedule_command_test.cpp render_module_test.cpp
                           plan_command_test.cpp validate_command_test.cpp
                           arguments_test.cpp run_manifest_test.cpp
                           DEPS fleet::world fleet_app nlohmann_json::nlohmann_json)
target_compile_definitions(app_test PRIVATE FLEET_BINARY="$<TARGET_FILE:fleet>"
                                            FLEET_VERSION="${PROJECT_VERSION}")
add_dependencies(app_test fleet)

# every world in worlds/ (each carries an `expect:` block), checked end to end by the binary
file(GLOB FLEET_CHECKED_WORLDS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/worlds/*.yaml)
list(SORT FLEET_CHECKED_WORLDS)
# the scaling worlds (100 and 1000 robots) take minutes: scripts/scaling_benchmark.sh runs them
list(FILTER FLEET_CHECKED_WORLDS EXCLUDE REGEX "/city[0-9]+\\.yaml$")
add_test(NAME scenario_expectations
         COMMAND fleet run --check --no-frames ${FLEET_CHECKED_WORLDS}
                 --out ${CMAKE_BINARY_DIR}/scenario_runs
                 --junit ${CMAKE_BINARY_DIR}/scenario_runs/junit.xml)

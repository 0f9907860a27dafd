fleet_test(app_test SOURCES fleet_cli_test.cpp DEPS fleet::world nlohmann_json::nlohmann_json)
target_compile_definitions(app_test PRIVATE FLEET_BINARY="$<TARGET_FILE:fleet>")
add_dependencies(app_test fleet)

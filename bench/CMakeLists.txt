find_package(benchmark REQUIRED)
add_executable(planning_bench planning_bench.cpp)
target_link_libraries(planning_bench PRIVATE fleet::planning fleet::world benchmark::benchmark)
target_compile_definitions(planning_bench PRIVATE
  FLEET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
fleet_warnings(planning_bench)

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE fleet::sim fleet::world benchmark::benchmark)
target_compile_definitions(sim_bench PRIVATE
  FLEET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  FLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
fleet_warnings(sim_bench)

add_executable(frames_bench frames_bench.cpp)
target_link_libraries(frames_bench PRIVATE fleet::views_gl fleet::world benchmark::benchmark)
target_compile_definitions(frames_bench PRIVATE FLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
fleet_warnings(frames_bench)

add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE fleet::render_gl benchmark::benchmark)
fleet_warnings(render_bench)

add_executable(coordination_bench coordination_bench.cpp)
target_link_libraries(coordination_bench PRIVATE fleet::coordination fleet::sim fleet::world
  benchmark::benchmark)
target_compile_definitions(coordination_bench PRIVATE FLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
fleet_warnings(coordination_bench)

add_executable(fallback_bench fallback_bench.cpp)
target_link_libraries(fallback_bench PRIVATE fleet::coordination fleet::world benchmark::benchmark)
target_compile_definitions(fallback_bench PRIVATE
  FLEET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
fleet_warnings(fallback_bench)

add_executable(team_bench team_bench.cpp)
target_link_libraries(team_bench PRIVATE fleet::sim fleet::world benchmark::benchmark)
target_compile_definitions(team_bench PRIVATE
  FLEET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
fleet_warnings(team_bench)

add_executable(physics_bench physics_bench.cpp)
target_link_libraries(physics_bench PRIVATE fleet::physics fleet::sensing fleet::sim fleet::world
  benchmark::benchmark)
target_compile_definitions(physics_bench PRIVATE
  FLEET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
fleet_warnings(physics_bench)
add_executable(memory_bench memory_bench.cpp)
target_link_libraries(memory_bench PRIVATE fleet::sim fleet::world)
target_compile_definitions(memory_bench PRIVATE
  FLEET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
fleet_warnings(memory_bench)

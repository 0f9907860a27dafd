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

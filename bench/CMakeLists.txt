find_package(benchmark REQUIRED)
add_executable(planning_bench planning_bench.cpp)
target_link_libraries(planning_bench PRIVATE fleet::planning fleet::world benchmark::benchmark)
target_compile_definitions(planning_bench PRIVATE
  FLEET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
fleet_warnings(planning_bench)

find_package(GTest REQUIRED)
include(GoogleTest)

# fleet_test(name SOURCES... DEPS...): one GoogleTest executable registered with ctest.
function(fleet_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    FLEET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    FLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  fleet_warnings(${name})
  # the test's own code is glue around the libraries (compiled as the build type says):
  # -O1 compiles it in two thirds of -O3's time
  target_compile_options(${name} PRIVATE -O1)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(world)
add_subdirectory(planning)
add_subdirectory(coordination)
add_subdirectory(comms)
add_subdirectory(sensing)
add_subdirectory(physics)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(views)
add_subdirectory(sweep)
add_subdirectory(app)
add_subdirectory(scripts)
add_subdirectory(package)
if(FLEET_PYTHON_MODULE_DIR)
  add_subdirectory(python)
endif()

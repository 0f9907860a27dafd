find_package(GTest REQUIRED)
include(GoogleTest)

# 0: every GoogleTest test is its own ctest test; N > 0: each executable runs as N ctest
# tests, one GoogleTest shard each (fewer process starts; a failure names the test in its log)
set(FLEET_TEST_SHARDS 0 CACHE STRING "GoogleTest shards per test executable (0: one ctest test per test)")

# OFF: the GoogleTest executables are not built (targets outside `all`) and only the end-to-end
# tests of the binary, the scripts and the package run. ./run.sh and ./test.sh configure
# build/ so; ./test.sh runs the unit tests in build-asan/, under the sanitizers
option(FLEET_BUILD_UNIT_TESTS "Build and register the GoogleTest unit tests" ON)

# fleet_test(name SOURCES... DEPS...): one GoogleTest executable registered with ctest.
function(fleet_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  if(NOT FLEET_BUILD_UNIT_TESTS)
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    FLEET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    FLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  fleet_warnings(${name})
  # the test's own code is glue around the libraries (compiled as the build type says):
  # -O1 compiles it in two thirds of -O3's time. In a sanitizer build it is not instrumented
  # (the libraries, the code under test, are; the executable links the sanitizers' runtimes):
  # planning_test's unit 26.5 s of compiler CPU instrumented, 7.8 s not, and the tests'
  # brute-force oracles run at full speed
  target_compile_options(${name} PRIVATE -O1)
  if(FLEET_SANITIZE)
    target_compile_options(${name} PRIVATE -fno-sanitize=all)
  endif()
  if(FLEET_UNITY_BUILD)
    # one unit per test executable: gtest's and the libraries' headers, most of a test
    # file's compile time, are parsed once (file-local names are unique per directory)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${name} PRIVATE -Wno-subobject-linkage)
    endif()
  endif()
  if(NOT FLEET_BUILD_UNIT_TESTS)
    return()
  elseif(FLEET_TEST_SHARDS GREATER 0)
    # a few processes per executable, each running a GoogleTest shard of its tests: what
    # ./test.sh's sanitizer pass uses, where each process start costs ~0.1 s
    math(EXPR last "${FLEET_TEST_SHARDS} - 1")
    list(LENGTH ARG_SOURCES sources)
    foreach(i RANGE ${last})
      add_test(NAME ${name}.shard${i} COMMAND ${name})
      # the bigger executables' shards start first (ctest runs higher COST first)
      set_tests_properties(${name}.shard${i} PROPERTIES COST ${sources}
        ENVIRONMENT "GTEST_TOTAL_SHARDS=${FLEET_TEST_SHARDS};GTEST_SHARD_INDEX=${i}")
    endforeach()
  else()
    gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
  endif()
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

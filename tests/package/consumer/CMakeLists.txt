# A project outside Fleet's tree, as a user would write it: finds the installed package and
# links one of its libraries (tests/package/package_test.sh builds and runs it).
cmake_minimum_required(VERSION 3.25)
project(FleetConsumer LANGUAGES CXX)

find_package(fleet 0.1 REQUIRED)

add_executable(plan_one_query main.cpp)
target_link_libraries(plan_one_query PRIVATE fleet::planning)
# the version the package says it is, for main.cpp to compare with fleet/version.hpp's
target_compile_definitions(plan_one_query PRIVATE PACKAGE_VERSION="${fleet_VERSION}")

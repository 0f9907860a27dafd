# A project outside Fleet's tree, as a user would write it: finds the installed package and
# links two of its libraries (tests/package/package_test.sh builds and runs them).
cmake_minimum_required(VERSION 3.25)
project(FleetConsumer LANGUAGES CXX)

find_package(fleet 0.1 REQUIRED)

add_executable(plan_one_query main.cpp)
target_link_libraries(plan_one_query PRIVATE fleet::planning)
# the version the package says it is, for main.cpp to compare with fleet/version.hpp's
target_compile_definitions(plan_one_query PRIVATE PACKAGE_VERSION="${fleet_VERSION}")

# the drawing backend on its own: fleet::render depends on fleet::core and on no module of the
# simulation (the pictures of simulations are fleet::views)
get_target_property(render_deps fleet::render INTERFACE_LINK_LIBRARIES)
if(render_deps MATCHES "fleet::(world|planning|coordination|comms|sensing|physics|control|sim|sweep|views)")
  message(FATAL_ERROR "fleet::render links more than fleet::core: ${render_deps}")
endif()
add_executable(draw_one_image draw_one_image.cpp)
target_link_libraries(draw_one_image PRIVATE fleet::render)

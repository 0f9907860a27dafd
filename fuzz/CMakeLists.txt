# libFuzzer targets (FLEET_FUZZ=ON, clang): each feeds its input to one of the real parsers
# and lets anything but the parser's own error type (a crash, a sanitizer report, another
# exception) stop the run. README.md "Robustness" has the commands.
function(fleet_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE FLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  fleet_warnings(${name})
endfunction()

# The PNG decoder of fleet_render, built on its own: the fuzzers need nothing else of render/
# (and views/, which was part of the same library once, does not compile with clang 14:
# src/views/sweep_plot.cpp captures a structured binding in a lambda, which clang accepts from
# version 16).
add_library(fleet_fuzz_png STATIC ${PROJECT_SOURCE_DIR}/src/render/image.cpp)
target_include_directories(fleet_fuzz_png PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(fleet_fuzz_png PRIVATE PNG::PNG)
fleet_warnings(fleet_fuzz_png)

fleet_fuzzer(world_loader_fuzz SOURCES world_loader_fuzz.cpp DEPS fleet::world fleet_fuzz_png)
fleet_fuzzer(movingai_map_fuzz SOURCES movingai_map_fuzz.cpp DEPS fleet::world)
fleet_fuzzer(movingai_scen_fuzz SOURCES movingai_scen_fuzz.cpp DEPS fleet::world)
fleet_fuzzer(heightmap_fuzz SOURCES heightmap_fuzz.cpp DEPS fleet::world fleet_fuzz_png)

add_custom_target(fleet_fuzzers DEPENDS world_loader_fuzz movingai_map_fuzz movingai_scen_fuzz
                                        heightmap_fuzz)

# Semantic targets: valid worlds mutated (world_semantic_fuzz) or generated (team_semantic_fuzz),
# then simulated for a bounded number of steps; they link the whole simulation (not render/).
fleet_fuzzer(world_semantic_fuzz SOURCES world_semantic_fuzz.cpp
             DEPS fleet::sim fleet::world fleet_fuzz_png yaml-cpp)
fleet_fuzzer(team_semantic_fuzz SOURCES team_semantic_fuzz.cpp DEPS fleet::sim fleet::world)
add_custom_target(fleet_semantic_fuzzers DEPENDS world_semantic_fuzz team_semantic_fuzz)

cmake_minimum_required(VERSION 3.25)
project(Fleet VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# floating point must not depend on the compiler's choice to fuse multiply-adds
add_compile_options(-ffp-contract=off)

option(FLEET_BUILD_TESTS "Build the unit tests" ON)
option(FLEET_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# the Python module is off in sanitizer and fuzz builds (an instrumented module cannot be
# loaded by an uninstrumented interpreter)
option(FLEET_BUILD_PYTHON "Build the fleet Python module (pybind11)" ON)
# every library may end up in a shared object (the Python module)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
option(FLEET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FLEET_SANITIZE)
  # any report fails the test that caused it (no recovery from undefined behaviour)
  # -O1 -g1 whatever the build type: half the compile time of -O2 -g (the sanitizer tree is
  # built on every ./test.sh), with line numbers still in every report
  # Left out for ./test.sh's time (it builds this tree on every run): UBSan's vptr check (a
  # polymorphic object's dynamic type at each member call and cast; Fleet has few interfaces,
  # and their misuse after free AddressSanitizer reports anyway) and ASan's use-after-scope
  # poisoning of each local (src/sim's first batch 61 -> 51 s of compiler CPU); heap and
  # stack overflows, use after free and leaks are all still reported
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr
                      -fno-sanitize-address-use-after-scope -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
  # executables at a fixed address: as position-independent executables they carry ~700k
  # relocations of the sanitizers' metadata, applied at every start (~50 ms per process; the
  # tests start thousands). The libraries stay PIC (libfleet_gl.so links some of them)
  add_link_options($<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-no-pie>)
endif()
# each module's sources compiled a few at a time as one unit, each test directory's as one
# (CMake unity build): the headers are parsed once per batch, which halves a fresh build.
# File-local names must be unique within a module (and within a test directory) for it to
# compile; OFF compiles file by file (quicker rebuilds after editing one file)
option(FLEET_UNITY_BUILD "Compile the libraries and tests as unity batches" ON)
option(FLEET_FUZZ "Build the libFuzzer targets in fuzz/ (clang only, see README Robustness)" OFF)
if(FLEET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FLEET_FUZZ needs clang: CC=clang CXX=clang++ cmake -DFLEET_FUZZ=ON ...")
  endif()
  # every library is instrumented for coverage and sanitized; fuzz/ links libFuzzer itself
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  # the usual fuzz-build switch: the PNG decoder then ignores CRCs and Adler-32 checksums
  add_compile_definitions(FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(FleetModule)

find_package(yaml-cpp 0.7 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d 2.4 REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

fleet_module(core
  SOURCES src/core/diagnostic.cpp src/core/polyline.cpp src/core/vec2.cpp
          src/core/content_hash.cpp src/core/safe_file_name.cpp src/core/csv.cpp
          src/core/thread_pool.cpp
          src/core/atomic_file.cpp
          src/core/shortest_number.cpp
  DEPS Eigen3::Eigen)
target_link_libraries(fleet_core PUBLIC Threads::Threads)  # thread_pool
fleet_module(world
  SOURCES src/world/movingai.cpp src/world/color.cpp src/world/world_loader.cpp
          src/world/yaml_reader.cpp src/world/world_overrides.cpp
          src/world/movingai_scenario.cpp src/world/input_file.cpp src/world/text_rules.cpp
          src/world/footprint.cpp
          src/world/random_scenario.cpp
  DEPS fleet::core)
target_link_libraries(fleet_world PRIVATE yaml-cpp)
fleet_module(planning
  SOURCES src/planning/grid_graph.cpp src/planning/grid_planner.cpp src/planning/prior_maps.cpp
  DEPS fleet::core fleet::world)
fleet_module(coordination
  SOURCES src/coordination/track.cpp src/coordination/collision_check.cpp
          src/coordination/coordination_diagram.cpp src/coordination/velocity_profile.cpp
          src/coordination/schedule_cost.cpp src/coordination/prioritised.cpp
          src/coordination/group_coordination.cpp src/coordination/team_coordination.cpp
          src/coordination/timed_path.cpp
          src/coordination/reservation_table.cpp src/coordination/spacetime_planner.cpp
          src/coordination/spacetime_team.cpp src/coordination/grid_fallback.cpp
          src/coordination/grid_fallback_search.cpp src/coordination/grid_fallback_compact.cpp
          src/coordination/schedule_check.cpp src/coordination/local_round.cpp
  DEPS fleet::core fleet::world fleet::planning)
fleet_module(comms
  SOURCES src/comms/message_bus.cpp
  DEPS fleet::core fleet::planning fleet::coordination)
fleet_module(sensing
  SOURCES src/sensing/sensor.cpp
  DEPS fleet::core)
fleet_module(physics
  SOURCES src/physics/physics_world.cpp src/physics/obstacle_blocks.cpp
  DEPS fleet::core fleet::world)
target_link_libraries(fleet_physics PRIVATE box2d::box2d)  # only physics/ sees Box2D
fleet_module(control
  SOURCES src/control/path_follower.cpp
  DEPS fleet::core)
fleet_module(sim
  SOURCES src/sim/simulation.cpp src/sim/agent.cpp src/sim/run_outputs.cpp
          src/sim/expectations.cpp src/sim/schedule_recorder.cpp
          src/sim/coordination_round.cpp src/sim/coordination_json.cpp src/sim/run_world.cpp
          src/sim/own_robot.cpp src/sim/team_view.cpp
  DEPS fleet::planning fleet::coordination fleet::comms fleet::sensing fleet::physics
       fleet::control)
target_link_libraries(fleet_sim PRIVATE nlohmann_json::nlohmann_json)
# render/: the drawing backend, which knows nothing of robots or runs (depends on core only;
# the only code that sees GL, OSMesa, libpng and FreeType). views/: pictures of Fleet's data
# drawn with it (scenes built from a simulation, frame recording, coordination diagrams, sweep
# and scaling plots; depends on sim and render, includes none of those libraries' headers).
# Each is two libraries, so that `fleet` links no OSMesa (linking it costs every process
# 90-190 ms before main): fleet::render (images, PNG, FreeType text, scenes, terrain, HUD,
# plot drawing) and fleet::render_gl (Renderer, OSMesa) on top of it; fleet::views and
# fleet::views_gl (FrameRecorder, which renders with render_gl). `fleet` links render and views
# and reaches the GL parts only through the module libfleet_gl.so (below); tests and
# benchmarks link them directly. All are compiled position-independent: the module is built
# from them.
fleet_module(render
  SOURCES src/render/image.cpp src/render/scene.cpp src/render/text.cpp src/render/terrain.cpp
          src/render/plot_canvas.cpp src/render/hud.cpp src/render/frame_png.cpp
  DEPS fleet::core Threads::Threads)
fleet_module(render_gl
  SOURCES src/render/renderer.cpp
  DEPS fleet::render)
target_link_libraries(fleet_render PRIVATE PNG::PNG ZLIB::ZLIB Freetype::Freetype)
target_link_libraries(fleet_render_gl PRIVATE PkgConfig::OSMESA)
fleet_module(views
  SOURCES src/views/scene_builder.cpp src/views/coordination_image.cpp
          src/views/diagram_plot.cpp src/views/sweep_plot.cpp src/views/scaling_plot.cpp
          src/views/frame_module_loader.cpp
  DEPS fleet::sim fleet::render Threads::Threads ${CMAKE_DL_LIBS})
fleet_module(views_gl
  SOURCES src/views/frame_recorder.cpp
  DEPS fleet::views fleet::render_gl)
set_target_properties(fleet_render fleet_render_gl fleet_views fleet_views_gl PROPERTIES
                      POSITION_INDEPENDENT_CODE ON)
# libfleet_gl.so, next to `fleet` in the build tree (and in <prefix>/lib/fleet when installed):
# FrameRecorder behind FrameSink (fleet/views/frame_module.hpp), opened by the loader in
# views (fleet/views/frame_module_loader.hpp) when the first frame is due. It holds render/
# and views/ itself (their archives' symbols kept local) and takes sim/, physics/, core/...
# from its host: the executable, which exports them (ENABLE_EXPORTS), or the Python module
# (made RTLD_GLOBAL by the loader first); only its entry point is exported.
add_library(fleet_gl MODULE src/views/frame_module.cpp)
target_include_directories(fleet_gl PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(fleet_gl PRIVATE $<TARGET_FILE:fleet_views_gl> $<TARGET_FILE:fleet_views>
                                       $<TARGET_FILE:fleet_render_gl> $<TARGET_FILE:fleet_render>
                                       PkgConfig::OSMESA PNG::PNG Freetype::Freetype
                                       Threads::Threads Eigen3::Eigen)
target_link_options(fleet_gl PRIVATE -Wl,--exclude-libs,ALL -Wl,-z,now)
add_dependencies(fleet_gl fleet_views_gl fleet_views fleet_render_gl fleet_render)
set_target_properties(fleet_gl PROPERTIES PREFIX "lib" OUTPUT_NAME fleet_gl
                                          LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
fleet_warnings(fleet_gl)
fleet_module(sweep
  SOURCES src/sweep/sweep_params.cpp src/sweep/sweep_results.cpp src/sweep/sweep_best.cpp
          src/sweep/sweep_runner.cpp src/sweep/sweep_session.cpp
  DEPS fleet::sim fleet::world Threads::Threads)
target_link_libraries(fleet_sweep PRIVATE nlohmann_json::nlohmann_json)

# the command line's logic apart from the commands (parsing X,Y and WxH arguments, output
# directories, the run manifest): in `fleet` and in app_test, which calls it directly
add_library(fleet_app STATIC src/app/arguments.cpp src/app/output_dir.cpp
                             src/app/run_manifest.cpp)
target_include_directories(fleet_app PUBLIC ${PROJECT_SOURCE_DIR}/src
                                     PRIVATE ${PROJECT_BINARY_DIR}/include)
target_link_libraries(fleet_app PUBLIC fleet::core PRIVATE nlohmann_json::nlohmann_json)
fleet_warnings(fleet_app)

add_executable(fleet src/app/main.cpp src/app/plan_command.cpp src/app/validate_command.cpp
                     src/app/run_command.cpp src/app/sweep_command.cpp
                     src/app/check_schedule_command.cpp src/app/render_module.cpp
                     src/app/plot_scaling_command.cpp)
target_include_directories(fleet PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fleet PRIVATE fleet_app fleet::views fleet::render fleet::sweep fleet::sim
                                    fleet::planning fleet::world CLI11::CLI11
                                    nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
fleet_warnings(fleet)
# the commands are glue (options, the libraries' calls, messages; the work is in the
# libraries), compiled for compile time: CLI11's and nlohmann_json's templates cost 52 s of
# compiler CPU at -O3; instrumented by the sanitizers 107 s at -O1, a third less at -O0
if(FLEET_SANITIZE)
  target_compile_options(fleet PRIVATE -O0)
else()
  target_compile_options(fleet PRIVATE -O1)
endif()
if(FLEET_UNITY_BUILD)
  # the commands share CLI11's headers, most of their compile time
  set_target_properties(fleet PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(fleet PRIVATE -Wno-subobject-linkage)
  endif()
endif()
# the GL module resolves sim/, physics/, core/... against the executable; building `fleet`
# builds it
set_target_properties(fleet PROPERTIES ENABLE_EXPORTS ON)
add_dependencies(fleet fleet_gl)
include(GNUInstallDirs)
install(TARGETS fleet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS fleet_gl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/fleet)
# the version header, the libraries, headers, man page and CMake package (find_package(fleet))
include(FleetPackage)
file(RELATIVE_PATH FLEET_GL_MODULE_INSTALL_DIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/fleet)
set_source_files_properties(src/app/render_module.cpp PROPERTIES COMPILE_DEFINITIONS
                            FLEET_GL_MODULE_INSTALL_DIR="${FLEET_GL_MODULE_INSTALL_DIR}")

if(FLEET_BUILD_PYTHON AND NOT FLEET_SANITIZE AND NOT FLEET_FUZZ)
  add_subdirectory(python)
endif()
if(FLEET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLEET_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(FLEET_FUZZ)
  add_subdirectory(fuzz)
endif()

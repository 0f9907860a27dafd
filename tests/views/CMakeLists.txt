fleet_test(views_test
  SOURCES diagram_plot_test.cpp scaling_plot_test.cpp sweep_plot_test.cpp
          frame_recorder_test.cpp coordination_image_test.cpp scene_builder_test.cpp
          frame_hud_test.cpp collision_marker_test.cpp frame_module_test.cpp
          frame_module_loader_test.cpp
          # the GL module's entry point, compiled in as into libfleet_gl.so (frame_module_test)
          ${PROJECT_SOURCE_DIR}/src/views/frame_module.cpp
  DEPS fleet::views_gl fleet::world)

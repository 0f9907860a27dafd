fleet_test(plot_test SOURCES diagram_plot_test.cpp scaling_plot_test.cpp sweep_plot_test.cpp
  DEPS fleet::views)
fleet_test(frame_recorder_test SOURCES frame_recorder_test.cpp DEPS fleet::views_gl fleet::world)
fleet_test(coordination_image_test SOURCES coordination_image_test.cpp
  DEPS fleet::views fleet::world)
fleet_test(scene_builder_test
  SOURCES scene_builder_test.cpp frame_hud_test.cpp collision_marker_test.cpp
  DEPS fleet::views_gl fleet::world)

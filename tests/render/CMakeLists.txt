fleet_test(render_test SOURCES image_test.cpp scene_test.cpp renderer_test.cpp gray_png_test.cpp
          terrain_render_test.cpp
  DEPS fleet::render)
fleet_test(plot_test SOURCES text_test.cpp diagram_plot_test.cpp scaling_plot_test.cpp DEPS fleet::render)
fleet_test(frame_recorder_test SOURCES frame_recorder_test.cpp DEPS fleet::render fleet::world)
fleet_test(coordination_image_test SOURCES coordination_image_test.cpp DEPS fleet::render fleet::world)
fleet_test(hud_test SOURCES hud_test.cpp frame_hud_test.cpp DEPS fleet::render fleet::world)
fleet_test(collision_marker_test SOURCES collision_marker_test.cpp DEPS fleet::render fleet::world)
fleet_test(sweep_plot_test SOURCES sweep_plot_test.cpp DEPS fleet::render_2d)

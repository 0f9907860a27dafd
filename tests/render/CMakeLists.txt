# the drawing backend on its own: links fleet::render(_gl) and nothing of the simulation
fleet_test(render_test SOURCES image_test.cpp frame_png_test.cpp scene_test.cpp renderer_test.cpp
          gray_png_test.cpp terrain_test.cpp text_test.cpp hud_test.cpp plot_canvas_test.cpp
  DEPS fleet::render_gl)
# render/ includes only core/ and itself; GL, libpng and FreeType only in src/render/
add_test(NAME render_backend_includes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/backend_includes_test.sh ${PROJECT_SOURCE_DIR})

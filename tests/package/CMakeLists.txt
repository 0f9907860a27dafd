# What `cmake --install` puts in a prefix, checked from outside the tree: the CMake package
# (a consumer project builds and runs against it), the binary, the man page.
set(FLEET_CONSUMER_ARGS -G ${CMAKE_GENERATOR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
if(FLEET_SANITIZE OR FLEET_FUZZ)
  # the sanitized archives need the sanitizer runtimes linked into the consumer
  list(APPEND FLEET_CONSUMER_ARGS "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
add_test(NAME package_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${FLEET_CONSUMER_ARGS})
set_tests_properties(package_consumer PROPERTIES TIMEOUT 120)

# docs/fleet.1 (hand-written) against the binary's --help texts, and rendered by groff
add_test(NAME man_page_options
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/man_page_test.sh options $<TARGET_FILE:fleet>
          ${PROJECT_SOURCE_DIR}/docs/fleet.1)
add_test(NAME man_page_renders
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/man_page_test.sh renders ${PROJECT_SOURCE_DIR}/docs/fleet.1)
set_tests_properties(man_page_renders PROPERTIES SKIP_RETURN_CODE 77)

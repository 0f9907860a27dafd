# What `cmake --install` puts in a prefix, checked from outside the tree: the CMake package
# (a consumer project builds and runs against it), the binary, the man pages.
set(FLEET_CONSUMER_ARGS -G ${CMAKE_GENERATOR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
if(FLEET_SANITIZE OR FLEET_FUZZ)
  # the sanitized archives need the sanitizer runtimes linked into the consumer
  list(APPEND FLEET_CONSUMER_ARGS "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
add_test(NAME package_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${FLEET_CONSUMER_ARGS})
# FLEET_MAN_PAGES=ON: the man pages must be installed too
set_tests_properties(package_consumer PROPERTIES TIMEOUT 120
                     ENVIRONMENT FLEET_MAN_PAGES=${FLEET_MAN_PAGES})

# the man pages help2man generates (cmake/FleetManPages.cmake) against the binary's --help
# texts, and rendered by groff; both skipped (77) when help2man was not found
if(FLEET_MAN_PAGES)
  add_test(NAME man_page_options
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/man_page_test.sh options $<TARGET_FILE:fleet>
            ${FLEET_MAN_DIR} ${PROJECT_SOURCE_DIR}/docs)
  add_test(NAME man_page_renders
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/man_page_test.sh renders ${FLEET_MAN_DIR})
else()
  add_test(NAME man_page_options COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/man_page_test.sh skipped)
  add_test(NAME man_page_renders COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/man_page_test.sh skipped)
endif()
set_tests_properties(man_page_options man_page_renders PROPERTIES SKIP_RETURN_CODE 77)

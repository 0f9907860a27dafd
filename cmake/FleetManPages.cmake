# The man pages, generated at build time by help2man from the binary's own --help texts (so
# they cannot drift from it): fleet.1 and, in git's style, one page per subcommand that
# `fleet --help` lists (fleet-run.1, fleet-plan.1, ...), into ${FLEET_MAN_DIR}, part of `all`,
# installed to share/man/man1. The sections help2man cannot produce (DESCRIPTION details,
# EXIT STATUS, FILES, EXAMPLES, SEE ALSO) come from docs/*.h2m. Without help2man the pages are
# not built nor installed (a message says so; the build goes on).
# Included by FleetPackage.cmake. Sets FLEET_MAN_PAGES (ON when the pages are built) and
# FLEET_MAN_DIR for tests/package.
set(FLEET_MAN_DIR ${PROJECT_BINARY_DIR}/man)
find_program(FLEET_HELP2MAN help2man DOC "help2man, which generates the man pages")
if(NOT FLEET_HELP2MAN)
  message(STATUS "help2man not found: the man pages (fleet.1, fleet-run.1, ...) are not built "
                 "nor installed (apt-get install help2man)")
  set(FLEET_MAN_PAGES OFF)
  return()
endif()
set(FLEET_MAN_PAGES ON)
find_package(Git QUIET)  # the pages' date: the last commit's (reproducible), see the script

file(GLOB FLEET_MAN_INCLUDES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.h2m)
set(FLEET_MAN_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/GenerateManPages.cmake)
# the script replaces ${FLEET_MAN_DIR} whole; fleet.1 stands for all the pages
add_custom_command(
  OUTPUT ${FLEET_MAN_DIR}/fleet.1
  COMMAND ${CMAKE_COMMAND} -DFLEET=$<TARGET_FILE:fleet> -DHELP2MAN=${FLEET_HELP2MAN}
          -DOUT_DIR=${FLEET_MAN_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/man.work
          -DDOCS_DIR=${PROJECT_SOURCE_DIR}/docs -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DVERSION=${PROJECT_VERSION} -DGIT=${GIT_EXECUTABLE} -P ${FLEET_MAN_SCRIPT}
  DEPENDS fleet ${FLEET_MAN_SCRIPT} ${FLEET_MAN_INCLUDES}
  COMMENT "Generating the man pages with help2man (${FLEET_MAN_DIR})"
  VERBATIM)
add_custom_target(fleet_man_pages ALL DEPENDS ${FLEET_MAN_DIR}/fleet.1)
install(DIRECTORY ${FLEET_MAN_DIR}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1
        FILES_MATCHING PATTERN "*.1")

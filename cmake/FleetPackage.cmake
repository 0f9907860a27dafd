# The installed Fleet (`cmake --install build --prefix P`): the `fleet` executable and its GL
# module (rules in the top CMakeLists.txt), the man page, the static libraries of every
# fleet_module() with the headers, and a CMake package: another project calls
# find_package(fleet) and links fleet::planning, fleet::sim, ... (tests/package/ does), the
# drawing backend fleet::render (on fleet::core alone) or the pictures of runs fleet::views;
# the GL parts fleet::render_gl and fleet::views_gl link OSMesa.
# Included by the top CMakeLists.txt after the last fleet_module().
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# fleet/version.hpp from project(VERSION): `fleet --version` and the package's users read it
# (in the build tree only `fleet` sees it: the libraries' compile lines stay as they were)
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/fleet/version.hpp @ONLY)
target_include_directories(fleet PRIVATE ${PROJECT_BINARY_DIR}/include)

get_property(FLEET_MODULE_TARGETS GLOBAL PROPERTY FLEET_MODULE_TARGETS)
install(TARGETS ${FLEET_MODULE_TARGETS} EXPORT fleetTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/fleet ${PROJECT_BINARY_DIR}/include/fleet
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

set(FLEET_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fleet)
install(EXPORT fleetTargets NAMESPACE fleet:: DESTINATION ${FLEET_PACKAGE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/fleetConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/fleetConfig.cmake
                              INSTALL_DESTINATION ${FLEET_PACKAGE_DIR})
# 0.x: a minor version may change the API
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fleetConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fleetConfig.cmake ${PROJECT_BINARY_DIR}/fleetConfigVersion.cmake
        DESTINATION ${FLEET_PACKAGE_DIR})

install(FILES ${PROJECT_SOURCE_DIR}/docs/fleet.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

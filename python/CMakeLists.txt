# The `fleet` Python module (pybind11): build/python/fleet.*.so, importable with
# PYTHONPATH=build/python. Built against Debian's python3 (/usr/bin/python3, where Debian's
# numpy and optuna live) unless Python3_EXECUTABLE says otherwise.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "fleet Python module: not built (needs Debian's python3-dev and pybind11-dev)")
  return()
endif()

pybind11_add_module(fleet_python MODULE NO_EXTRAS fleet_module.cpp)
set_target_properties(fleet_python PROPERTIES OUTPUT_NAME fleet
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
# frames come from the GL module libfleet_gl.so, opened when frames_dir is first given (the
# module does not link OSMesa: `import fleet` stays cheap); built with it
target_link_libraries(fleet_python PRIVATE fleet::views fleet::render fleet::sim fleet::planning
                                           fleet::world)
add_dependencies(fleet_python fleet_gl)
fleet_warnings(fleet_python)
set(FLEET_PYTHON_MODULE_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)
set(FLEET_PYTHON ${Python3_EXECUTABLE} PARENT_SCOPE)
# installed where Debian's python3 looks for modules under the prefix (/usr/local by default:
# /usr/local/lib/python3.11/dist-packages)
set(FLEET_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the fleet Python module, relative to the prefix")
install(TARGETS fleet_python LIBRARY DESTINATION ${FLEET_PYTHON_INSTALL_DIR})
# where the installed module finds the installed GL module (<prefix>/lib/fleet)
include(GNUInstallDirs)
file(RELATIVE_PATH FLEET_GL_MODULE_FROM_PYTHON ${CMAKE_INSTALL_PREFIX}/${FLEET_PYTHON_INSTALL_DIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/fleet)
target_compile_definitions(fleet_python PRIVATE FLEET_VERSION="${PROJECT_VERSION}"
                           FLEET_GL_MODULE_FROM_PYTHON="${FLEET_GL_MODULE_FROM_PYTHON}")

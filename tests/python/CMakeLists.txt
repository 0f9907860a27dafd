# The Python module's tests: plain unittest, with the module from the build tree.
add_test(NAME python_module
  COMMAND ${FLEET_PYTHON} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR} -p "*_test.py" -v)
# the longest test of build/: started first (ctest runs higher COST first)
set_tests_properties(python_module PROPERTIES TIMEOUT 600 COST 100
  ENVIRONMENT "PYTHONPATH=${FLEET_PYTHON_MODULE_DIR};FLEET_BINARY=$<TARGET_FILE:fleet>;FLEET_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# fleet_warnings(target): the project's warning set, applied per target.
# GCC 12's -Wrestrict and -Wmaybe-uninitialized misfire inside libstdc++'s std::string at -O2
# (GCC bugs 105329, 107138), so they are off for GCC 12 only.
function(fleet_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(NOT target MATCHES "_test$")  # tests: no -Wconversion noise from <random> arithmetic
    target_compile_options(${target} PRIVATE -Wconversion -Wno-sign-conversion)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict -Wno-maybe-uninitialized)
  endif()
endfunction()

# fleet_module(name SOURCES... DEPS...): one static library per module, include/ PUBLIC,
# src/ PRIVATE; fleet::name in the build tree and in the installed package (FleetPackage.cmake
# installs every module).
function(fleet_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(fleet_${name} STATIC ${ARG_SOURCES})
  add_library(fleet::${name} ALIAS fleet_${name})
  set_target_properties(fleet_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY FLEET_MODULE_TARGETS fleet_${name})
  target_include_directories(fleet_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                           PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(fleet_${name} PUBLIC ${ARG_DEPS})
  target_compile_features(fleet_${name} PUBLIC cxx_std_20)
  fleet_warnings(fleet_${name})
  if(FLEET_UNITY_BUILD)
    set_target_properties(fleet_${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    # in a batch every .cpp is an included file, so GCC flags a class whose member's type is
    # file-local (text.cpp's glyph cache) although each .cpp stays self-contained
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(fleet_${name} PRIVATE -Wno-subobject-linkage)
    endif()
  endif()
endfunction()

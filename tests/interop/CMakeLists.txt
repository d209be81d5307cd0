# Issue #6, an external DDS tool: passid_cyclone_echo, an Eclipse Cyclone DDS (Debian's
# cyclonedds-dev, idlc from cyclonedds-tools) subscriber of talos/robot_state and
# talos/tank_state, and a test that runs it against the Fast DDS services (README of idl/).
if(NOT CycloneDDS_FOUND OR NOT PASSID_CYCLONE_IDLC)
  message(STATUS "tests/interop skipped: Cyclone DDS (cyclonedds-dev, cyclonedds-tools) not found")
  return()
endif()

# C types from our IDL, generated at build time into the build folder. idlc resolves
# `#include "Common.idl"` through -I and emits `#include "Common.h"`, so Common.idl is
# compiled too.
set(_idl_dir ${PROJECT_SOURCE_DIR}/idl)
set(_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/cyclone_generated)
file(MAKE_DIRECTORY ${_gen_dir})
set(_gen_sources)
foreach(_idl Common Robot Telemetry)
  add_custom_command(
    OUTPUT ${_gen_dir}/${_idl}.c ${_gen_dir}/${_idl}.h
    COMMAND ${PASSID_CYCLONE_IDLC} -l c -I ${_idl_dir} -o ${_gen_dir} ${_idl_dir}/${_idl}.idl
    DEPENDS ${_idl_dir}/${_idl}.idl ${_idl_dir}/Common.idl
    COMMENT "idlc (Cyclone DDS) ${_idl}.idl"
    VERBATIM)
  list(APPEND _gen_sources ${_gen_dir}/${_idl}.c)
endforeach()

add_executable(passid_cyclone_echo passid_cyclone_echo.c ${_gen_sources})
target_include_directories(passid_cyclone_echo PRIVATE ${_gen_dir})
target_link_libraries(passid_cyclone_echo PRIVATE CycloneDDS::ddsc m)
set_target_properties(passid_cyclone_echo PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_definitions(passid_cyclone_echo PRIVATE
  PASSID_CYCLONE_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds_loopback.xml")

# the services and the echo as child processes (like tests/integration)
add_executable(test_cyclone_interop test_cyclone_interop.cpp)
target_link_libraries(test_cyclone_interop PRIVATE passid::cli GTest::gtest GTest::gtest_main)
target_compile_definitions(test_cyclone_interop PRIVATE PASSID_CONFIG_DIR="${PASSID_CONFIG_DIR}"
  PASSID_SERVICES_DIR="${PROJECT_BINARY_DIR}/services"
  PASSID_CYCLONE_ECHO="$<TARGET_FILE:passid_cyclone_echo>"
  PASSID_CYCLONE_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds_loopback.xml")
add_dependencies(test_cyclone_interop passid_cyclone_echo passid-sim passid-controller
  passid-planner)
gtest_discover_tests(test_cyclone_interop DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

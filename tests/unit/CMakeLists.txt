# Unit tests, one folder per library.
# passid_add_test(<name> [SERIAL] SOURCES ... LIBS ...): a GoogleTest binary registered with
# ctest; SERIAL runs its tests alone (real processes whose figures need a quiet machine).
function(passid_add_test name)
  cmake_parse_arguments(T "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PASSID_CONFIG_DIR="${PASSID_CONFIG_DIR}" PASSID_REFERENCE_DIR="${PASSID_REFERENCE_DIR}")
  if(T_SERIAL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

foreach(dir config dynamics qp wbc robot_model dynamics_oracle sim_bridge wbc_messages
    force_scenario walk terrain control estimation passivity_monitor passivity_evidence dds cli
    cli_run view)
  add_subdirectory(${dir})
endforeach()

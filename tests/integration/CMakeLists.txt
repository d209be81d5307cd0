# Multi-process tests over real DDS: the service executables run as child processes.
# passid_add_integration_test(<name> SOURCES ... LIBS ... SERVICES <exe targets>)
function(passid_add_integration_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;SERVICES" ${ARGN})
  foreach(t ${T_LIBS} ${T_SERVICES})
    if(t MATCHES "^passid" AND NOT TARGET ${t})
      return()  # a part of it is not in this build (PASSID_COMPONENTS)
    endif()
  endforeach()
  add_executable(${name} ${T_SOURCES} ${PROJECT_SOURCE_DIR}/services/cli/child_process.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/services/cli)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PASSID_CONFIG_DIR="${PASSID_CONFIG_DIR}"
    PASSID_SERVICES_DIR="${PROJECT_BINARY_DIR}/services")
  if(T_SERVICES)
    add_dependencies(${name} ${T_SERVICES})
  endif()
  # one at a time: they time themselves against the wall clock and share the 2 cores
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endfunction()

passid_add_integration_test(test_lockstep_loop SOURCES test_lockstep_loop.cpp
  LIBS passid_dds SERVICES passid-sim passid-controller passid-planner)

passid_add_integration_test(test_force_scenario_run SOURCES test_force_scenario_run.cpp
  LIBS nlohmann_json::nlohmann_json SERVICES passid passid-sim passid-controller passid-planner
  passid-monitor)
passid_add_integration_test(test_walk_scenario_run SOURCES test_walk_scenario_run.cpp
  LIBS nlohmann_json::nlohmann_json SERVICES passid passid-sim passid-controller passid-planner
  passid-monitor)
passid_add_integration_test(test_realtime_deadline SOURCES test_realtime_deadline.cpp
  LIBS passid_dds SERVICES passid-sim passid-controller passid-planner)
passid_add_integration_test(test_two_hosts SOURCES test_two_hosts.cpp
  LIBS passid_dds SERVICES passid-sim passid-controller passid-planner)
passid_add_integration_test(test_runtime_parameters SOURCES test_runtime_parameters.cpp
  LIBS passid_dds SERVICES passid-sim passid-controller passid-planner passid-monitor)
passid_add_integration_test(test_gain_ramp_allocation SOURCES test_gain_ramp_allocation.cpp
  LIBS passid_controller_component)
passid_add_integration_test(test_external_walk_plan SOURCES test_external_walk_plan.cpp
  LIBS passid_dds passid_planner_component SERVICES passid-sim passid-planner)

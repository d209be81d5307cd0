# Multi-process tests over real DDS: the service executables run as child processes.
# passid_add_integration_test(<name> SOURCES ... LIBS ... SERVICES <exe targets>)
function(passid_add_integration_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;SERVICES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE passid::cli ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PASSID_CONFIG_DIR="${PASSID_CONFIG_DIR}"
    PASSID_SERVICES_DIR="${PROJECT_BINARY_DIR}/services")
  if(T_SERVICES)
    add_dependencies(${name} ${T_SERVICES})
  endif()
  # one at a time: they time themselves against the wall clock and share the 2 cores
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endfunction()

passid_add_integration_test(test_lockstep_loop SOURCES test_lockstep_loop.cpp
  LIBS passid::dds SERVICES passid-sim passid-controller passid-planner)
passid_add_integration_test(test_force_scenario_run SOURCES test_force_scenario_run.cpp
  SERVICES passid passid-sim passid-controller passid-planner passid-monitor)
passid_add_integration_test(test_walk_scenario_run SOURCES test_walk_scenario_run.cpp
  SERVICES passid passid-sim passid-controller passid-planner passid-monitor)
passid_add_integration_test(test_realtime_deadline SOURCES test_realtime_deadline.cpp
  LIBS passid::dds SERVICES passid-sim passid-controller passid-planner)
passid_add_integration_test(test_two_hosts SOURCES test_two_hosts.cpp
  LIBS passid::dds SERVICES passid-sim passid-controller passid-planner)
passid_add_integration_test(test_runtime_parameters SOURCES test_runtime_parameters.cpp
  LIBS passid::dds SERVICES passid-sim passid-controller passid-planner passid-monitor)
passid_add_integration_test(test_gain_ramp_allocation SOURCES test_gain_ramp_allocation.cpp
  LIBS passid::control)
passid_add_integration_test(test_external_walk_plan SOURCES test_external_walk_plan.cpp
  LIBS passid::dds passid::planner_bridge passid::sim_bridge_core SERVICES passid-sim
  passid-planner)
passid_add_integration_test(test_stress_lockstep SOURCES test_stress_lockstep.cpp
  SERVICES passid passid-sim passid-controller passid-planner passid-monitor)

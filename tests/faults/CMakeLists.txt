# Fault injection (issue #20): bad files, bad command lines, a buggy or hostile DDS peer, stopped
# and killed processes, a full disk. Real processes on loopback; every loop bounded.
# passid_add_fault_test(<name> SOURCES ... LIBS ... SERVICES <exe targets>)
function(passid_add_fault_test name)
  passid_add_integration_test(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration)
endfunction()

passid_add_fault_test(test_bad_configuration SOURCES test_bad_configuration.cpp SERVICES passid)
passid_add_fault_test(test_truthful_reports SOURCES test_truthful_reports.cpp
  LIBS passid::dds passid::sim_bridge_core
  SERVICES passid passid-sim passid-controller passid-planner passid-monitor)
passid_add_fault_test(test_bad_urdf SOURCES test_bad_urdf.cpp LIBS passid::dynamics
  SERVICES passid)
passid_add_fault_test(test_parameter_flood SOURCES test_parameter_flood.cpp LIBS passid::dds
  SERVICES passid passid-sim passid-controller passid-planner)
passid_add_fault_test(test_hostile_peer SOURCES test_hostile_peer.cpp LIBS passid::dds
  SERVICES passid passid-sim passid-controller passid-planner passid-monitor)

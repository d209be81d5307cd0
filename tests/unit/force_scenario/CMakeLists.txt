# The force-contact scenario (Sec. VI-A) in one process on the Bullet plant; timeline units.
if(NOT TARGET passid_planner_inprocess OR NOT TARGET passid_sim_bridge_core)
  return()
endif()
passid_add_test(test_force_scenario SOURCES test_force_scenario.cpp LIBS passid_planner_inprocess)
passid_add_test(test_reference_timeline SOURCES test_reference_timeline.cpp LIBS passid_planner_core)
passid_add_test(test_timeline_allocation SOURCES test_timeline_allocation.cpp LIBS passid_wbc)

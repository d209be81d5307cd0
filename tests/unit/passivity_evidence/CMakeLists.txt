# Evidence that the passivity checks can fail: defects injected into the controller are caught
# by the monitor's independent check on the force scenario (in one process, the Bullet plant).
if(NOT TARGET passid_planner_inprocess OR NOT TARGET passid_sim_bridge_core)
  return()
endif()
passid_add_test(test_passivity_mutations SOURCES test_mutations.cpp LIBS passid_planner_inprocess)

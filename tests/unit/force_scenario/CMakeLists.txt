# The force-contact scenario (Sec. VI-A) in one process on the Bullet plant; timeline units.
passid_add_test(test_force_scenario SOURCES test_force_scenario.cpp LIBS passid::inprocess)
passid_add_test(test_reference_timeline SOURCES test_reference_timeline.cpp
  LIBS passid::control passid::planning passid::scenario)
passid_add_test(test_timeline_allocation SOURCES test_timeline_allocation.cpp LIBS passid::wbc)

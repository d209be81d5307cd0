# The walking pattern generator (ZMP preview, footsteps, timeline) and the 20 cm step walk
# (Sec. VI-B) in one process on the Bullet plant.
passid_add_test(test_walk_plan SOURCES test_zmp_preview.cpp test_walk_plan.cpp
  LIBS passid::planning)
passid_add_test(test_walk_scenario SOURCES test_walk_scenario.cpp LIBS passid::inprocess)
passid_add_test(test_walk_allocation SOURCES test_walk_allocation.cpp LIBS passid::inprocess)
passid_add_test(test_walk_posture SOURCES test_walk_posture.cpp LIBS passid::inprocess)

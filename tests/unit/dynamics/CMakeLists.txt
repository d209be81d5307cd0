# Unit tests of components/dynamics on the TALOS model.
passid_add_test(test_dynamics
  SOURCES test_model.cpp test_kinematics.cpp test_dynamics.cpp
  LIBS passid::dynamics)
passid_add_test(test_dynamics_allocation SOURCES test_allocation.cpp LIBS passid::dynamics)

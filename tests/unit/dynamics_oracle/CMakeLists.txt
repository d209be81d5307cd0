# Independent oracle for passid_dynamics: Bullet's btMultiBody ABA (double) on the TALOS model.
passid_add_test(test_bullet_oracle SOURCES test_bullet_oracle.cpp
  LIBS passid::sim_bridge_core passid::dynamics)

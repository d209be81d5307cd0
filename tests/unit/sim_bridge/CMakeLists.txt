# The Bullet plant of TALOS (sim_bridge): standing, momentum, model consistency, F/T, world, config.
passid_add_test(test_sim_plant
  SOURCES test_standing.cpp test_free_floating.cpp test_force_torque.cpp test_config.cpp test_events.cpp
    test_actuators.cpp
  LIBS passid::sim_bridge_core passid::dynamics)
passid_add_test(test_arm_blend SOURCES test_arm_blend.cpp LIBS passid::sim_bridge_core)

# control::ControlCycle, the cycle the controller component and the in-process runner both run.
passid_add_test(test_control_cycle SOURCES test_control_cycle.cpp LIBS passid::inprocess)

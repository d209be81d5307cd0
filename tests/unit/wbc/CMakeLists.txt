# Unit, closed-loop and allocation tests of components/wbc.
passid_add_test(test_wbc SOURCES test_closed_loop.cpp LIBS passid::wbc)
passid_add_test(test_wbc_units SOURCES test_energy_tank.cpp test_tasks.cpp test_contact.cpp
  test_controller_config.cpp LIBS passid::wbc)
passid_add_test(test_wbc_step_allocation SOURCES test_step_allocation.cpp LIBS passid::wbc)

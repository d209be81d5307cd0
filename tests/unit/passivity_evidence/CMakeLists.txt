# Evidence for the passivity claim on the Bullet plant in one process: defects injected into the
# controller are caught by the monitor's checks of the plant's energy (mutations); the storage
# stays >= 0 with gains that break Sec. V-A's condition; the fallback is passive; hard contacts.
passid_add_test(test_passivity_mutations SOURCES test_mutations.cpp LIBS passid::inprocess)
passid_add_test(test_storage_and_fallback SOURCES test_storage_and_fallback.cpp
  LIBS passid::inprocess)
passid_add_test(test_contact_modes SOURCES test_contact_modes.cpp LIBS passid::inprocess)
passid_add_test(test_paper_timing SOURCES test_paper_timing.cpp LIBS passid::inprocess)
passid_add_test(test_tank_degradation SOURCES test_tank_degradation.cpp LIBS passid::inprocess)
passid_add_test(test_port_torque SOURCES test_port_torque.cpp LIBS passid::inprocess)

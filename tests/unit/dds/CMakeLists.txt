passid_add_test(test_dds_runtime SOURCES test_dds_runtime.cpp test_scheduling.cpp LIBS passid::dds)
# its own binary: the allocation counter replaces malloc for the whole binary
passid_add_test(test_batch_slots SOURCES test_batch_slots.cpp LIBS passid::dds)

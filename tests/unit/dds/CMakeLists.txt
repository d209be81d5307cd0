passid_add_test(test_dds_runtime SOURCES test_dds_runtime.cpp test_scheduling.cpp LIBS passid::dds)

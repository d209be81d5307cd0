passid_add_test(test_dds_runtime SOURCES test_dds_runtime.cpp LIBS passid::dds)

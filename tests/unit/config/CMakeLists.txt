# passid::config: the one reader, its overrides and merges.
passid_add_test(test_config SOURCES test_config.cpp LIBS passid::config)

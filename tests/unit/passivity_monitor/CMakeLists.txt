# The passivity monitor: the DDS-free core, its allocation freedom, and the executable over DDS.
passid_add_test(test_monitor_checks
  SOURCES test_consistency_check.cpp test_independent_check.cpp test_sample_matcher.cpp
    test_monitor_config.cpp
  LIBS passid::passivity_monitor_core)
passid_add_test(test_monitor_allocation
  SOURCES test_monitor_allocation.cpp
  LIBS passid::passivity_monitor_core)
passid_add_test(test_monitor_dds SOURCES test_monitor_dds.cpp
  LIBS passid::dds passid::passivity_monitor_core nlohmann_json::nlohmann_json)
target_compile_definitions(test_monitor_dds PRIVATE
  PASSID_MONITOR_EXE="$<TARGET_FILE:passid-monitor>")
add_dependencies(test_monitor_dds passid-monitor)

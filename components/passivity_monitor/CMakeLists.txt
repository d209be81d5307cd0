# passid_passivity_monitor_core: the DDS-free checks (seq matching, storage balance, tank
# bounds, configuration); passid_passivity_monitor: the DDS component around them.
add_library(passid_passivity_monitor_core
  src/consistency_check.cpp
  src/independent_check.cpp
  src/sample_matcher.cpp
  src/monitor_config.cpp
  src/monitor_summary.cpp)
add_library(passid::passivity_monitor_core ALIAS passid_passivity_monitor_core)
target_include_directories(passid_passivity_monitor_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_passivity_monitor_core PUBLIC passid::config
  PRIVATE nlohmann_json::nlohmann_json)

add_library(passid_passivity_monitor
  src/monitor_component.cpp)
add_library(passid::passivity_monitor ALIAS passid_passivity_monitor)
target_link_libraries(passid_passivity_monitor PUBLIC passid::passivity_monitor_core passid::dds)

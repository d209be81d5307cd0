# passid_passivity_monitor_core: the DDS-free checks (seq matching, storage balance, tank
# bounds, configuration); passid_passivity_monitor: the DDS component around them.
find_package(yaml-cpp REQUIRED)
add_library(passid_passivity_monitor_core
  src/consistency_check.cpp
  src/independent_check.cpp
  src/sample_matcher.cpp
  src/monitor_config.cpp
  src/monitor_summary.cpp)
target_include_directories(passid_passivity_monitor_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_passivity_monitor_core PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

if(TARGET passid_dds)
  add_library(passid_passivity_monitor
    src/monitor_component.cpp)
  target_link_libraries(passid_passivity_monitor
    PUBLIC passid_passivity_monitor_core passid_dds)
endif()

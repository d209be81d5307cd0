# passid_config: the configuration files' reader (the one place yaml-cpp is used), its error type,
# the --set overrides, where the installed data lives, and the atomic write of result files.
add_library(passid_config
  src/atomic_file.cpp
  src/node.cpp
  src/monitor_section.cpp
  src/paths.cpp)
add_library(passid::config ALIAS passid_config)
target_include_directories(passid_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_config PRIVATE yaml-cpp)
target_compile_definitions(passid_config PRIVATE PASSID_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PASSID_DATA_INSTALL_DIR="${PASSID_DATA_INSTALL_DIR}")

# services: the `passid` command-line tool (and, later, one executable per DDS component).
add_executable(passid
  cli/main.cpp
  cli/json_io.cpp
  cli/model_command.cpp)
target_link_libraries(passid PRIVATE passid_dynamics CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(passid PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

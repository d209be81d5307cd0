# Tests of the `passid` command-line tool, run as a real process.
passid_add_test(test_cli SOURCES test_model_command.cpp
  LIBS passid::dynamics nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE PASSID_CLI="$<TARGET_FILE:passid>")
add_dependencies(test_cli passid)

# `passid run`'s recorder and run folder on real DDS, and `passid param|echo|run` as processes.
passid_add_test(test_cli_recorder SOURCES test_recorder.cpp LIBS passid::cli)
passid_add_test(test_cli_processes SOURCES test_cli_processes.cpp LIBS passid::cli)
target_compile_definitions(test_cli_processes PRIVATE PASSID_CLI="$<TARGET_FILE:passid>"
  PASSID_SERVICES_DIR="$<TARGET_FILE_DIR:passid>")
add_dependencies(test_cli_processes passid)

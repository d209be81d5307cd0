# `passid run`'s recorder and run folder on real DDS, and `passid param|echo|run` as processes.
if(NOT TARGET passid OR NOT TARGET passid_dds OR NOT TARGET passid_planner_core)
  return()
endif()
set(cli_dir ${PROJECT_SOURCE_DIR}/services/cli)

passid_add_test(test_cli_recorder SOURCES test_recorder.cpp ${cli_dir}/recorder.cpp
  ${cli_dir}/msg_csv.cpp ${cli_dir}/run_folder.cpp ${cli_dir}/run_summary.cpp
  LIBS passid_dds passid_planner_core nlohmann_json::nlohmann_json)
target_include_directories(test_cli_recorder PRIVATE ${cli_dir})

passid_add_test(test_cli_processes SOURCES test_cli_processes.cpp ${cli_dir}/child_process.cpp
  LIBS passid_dds nlohmann_json::nlohmann_json)
target_include_directories(test_cli_processes PRIVATE ${cli_dir})
target_compile_definitions(test_cli_processes PRIVATE PASSID_CLI="$<TARGET_FILE:passid>"
  PASSID_SERVICES_DIR="$<TARGET_FILE_DIR:passid>")
add_dependencies(test_cli_processes passid)

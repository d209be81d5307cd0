# `passid run`'s recorder and run folder on real DDS, and `passid param|echo|run` as processes.
passid_add_test(test_cli_recorder SOURCES test_recorder.cpp LIBS passid::cli)
# Serial: PassidRun's lockstep run asserts 0 lost samples, which holds on a quiet machine; under
# load (another test's plant beside it) the best-effort telemetry loses and reports samples
# (components/dds/README.md), which the lossless telemetry of the distributed-loop issue is for.
passid_add_test(test_cli_processes SERIAL SOURCES test_cli_processes.cpp LIBS passid::cli)
target_compile_definitions(test_cli_processes PRIVATE PASSID_CLI="$<TARGET_FILE:passid>"
  PASSID_SERVICES_DIR="$<TARGET_FILE_DIR:passid>")
add_dependencies(test_cli_processes passid)
passid_add_test(test_cli_security SOURCES test_security.cpp LIBS passid::cli)

# services: passid::cli (the `passid` tool's commands, a library the tests link), passid::view
# (`passid view`), the `passid`
# executable and one executable per DDS component; their install rules and the systemd units.
add_library(passid_cli
  cli/src/json_io.cpp
  cli/src/model_command.cpp
  cli/src/msg_json.cpp
  cli/src/topics_command.cpp
  cli/src/echo_command.cpp
  cli/src/param_command.cpp
  cli/src/run_command.cpp
  cli/src/recorder.cpp
  cli/src/writer_gaps.cpp
  cli/src/msg_csv.cpp
  cli/src/child_process.cpp
  cli/src/run_folder.cpp
  cli/src/run_summary.cpp
  cli/src/plot_runner.cpp
  cli/src/security_command.cpp
  cli/src/robot_description_file.cpp)
add_library(passid::cli ALIAS passid_cli)
target_include_directories(passid_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli/include)
target_link_libraries(passid_cli PUBLIC passid::dds passid::scenario passid::planning
  passid::run_analysis passid::dynamics passid::config CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE passid::sim_bridge_core passid::wbc_messages passid::inprocess)
target_compile_definitions(passid_cli PRIVATE PASSID_VERSION="${PROJECT_VERSION}")

add_subdirectory(view)  # passid::view and its page

add_executable(passid cli/main.cpp)
target_link_libraries(passid PRIVATE passid::cli passid::view)
add_dependencies(passid passid_view_page)
target_compile_definitions(passid PRIVATE PASSID_VERSION="${PROJECT_VERSION}")
set_target_properties(passid PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# One component executable in build/services/.
function(passid_add_service exe main)
  add_executable(${exe} ${main})
  target_link_libraries(${exe} PRIVATE ${ARGN})
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/services)
endfunction()
passid_add_service(passid-sim sim/main.cpp passid::sim_component)
passid_add_service(passid-controller controller/main.cpp passid::controller)
passid_add_service(passid-planner planner/main.cpp passid::planner_bridge)
passid_add_service(passid-monitor monitor/main.cpp passid::passivity_monitor)
passid_add_service(passid-container container/main.cpp passid::sim_component passid::controller
  passid::planner_bridge passid::passivity_monitor)

install(TARGETS passid passid-sim passid-controller passid-planner passid-monitor passid-container
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# systemd unit templates and an example instance file, with the paths of the prefix they are
# installed to (cmake --install --prefix, or /usr in the .deb): configured at install time.
set(passid_units passid-sim@.service passid-controller@.service passid-planner@.service
  passid-monitor@.service passid@.target)
install(CODE "
  set(PASSID_INSTALLED_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(PASSID_INSTALLED_DATADIR \"\${CMAKE_INSTALL_PREFIX}/${PASSID_DATA_INSTALL_DIR}\")
  foreach(unit ${passid_units})
    configure_file(${CMAKE_CURRENT_SOURCE_DIR}/systemd/\${unit}
      \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/system/\${unit}\" @ONLY)
  endforeach()
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/systemd/example.env
    \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${PASSID_DATA_INSTALL_DIR}/systemd/example.env\" @ONLY)
  message(STATUS \"Installing: systemd units to \${CMAKE_INSTALL_PREFIX}/lib/systemd/system\")
")

# services: the `passid` command-line tool and one executable per DDS component. Each target
# joins when the libraries it needs are part of this build (PASSID_COMPONENTS).
if(TARGET passid_dynamics)
  add_executable(passid
    cli/main.cpp
    cli/json_io.cpp
    cli/model_command.cpp)
  target_link_libraries(passid PRIVATE passid_dynamics CLI11::CLI11 nlohmann_json::nlohmann_json)
  set_target_properties(passid PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # topics, echo, param over the DDS runtime; run also needs the scenario files (planner_core)
  if(TARGET passid_dds)
    target_sources(passid PRIVATE cli/msg_json.cpp cli/topics_command.cpp cli/echo_command.cpp
      cli/param_command.cpp)
    target_link_libraries(passid PRIVATE passid_dds)
    target_compile_definitions(passid PRIVATE PASSID_CLI_DDS)
    if(TARGET passid_planner_core)
      target_sources(passid PRIVATE cli/run_command.cpp cli/recorder.cpp cli/msg_csv.cpp
        cli/child_process.cpp cli/run_folder.cpp cli/run_summary.cpp cli/plot_runner.cpp)
      target_link_libraries(passid PRIVATE passid_planner_core)
      target_compile_definitions(passid PRIVATE PASSID_CLI_RUN
        PASSID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    endif()
  endif()
endif()

# passid_add_service(<exe> <main.cpp> LIBS ...): one component executable in build/services/.
function(passid_add_service exe main)
  cmake_parse_arguments(S "" "" "LIBS" ${ARGN})
  foreach(lib ${S_LIBS})
    if(NOT TARGET ${lib})
      return()
    endif()
  endforeach()
  add_executable(${exe} ${main})
  target_link_libraries(${exe} PRIVATE ${S_LIBS})
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/services)
endfunction()

file(GLOB passid_service_files ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(f ${passid_service_files})
  get_filename_component(dir ${f} DIRECTORY)
  add_subdirectory(${dir})
endforeach()

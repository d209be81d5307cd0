# passid_dds: the DDS runtime every component shares (participant, QoS profiles, typed readers
# and writers, lifecycle and signals, runtime parameters).
add_library(passid_dds
  src/participant.cpp
  src/decimation_filter.cpp
  src/security.cpp
  src/shutdown_signal.cpp
  src/component.cpp
  src/parameter_server.cpp
  src/command_line.cpp
  src/scheduling.cpp
  src/ready_announcer.cpp
  src/event_writer.cpp)
add_library(passid::dds ALIAS passid_dds)
target_include_directories(passid_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_dds PUBLIC passid::msgs fastrtps CLI11::CLI11 PRIVATE passid::config)

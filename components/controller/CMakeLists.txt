# passid_controller_component: the wbc controller as a DDS component (state + references in,
# torque, tank state and status out; contact-loss handling; runtime parameters).
add_library(passid_controller_component
  src/controller_component.cpp
  src/controller_parameters.cpp
  src/gain_ramps.cpp)
target_include_directories(passid_controller_component PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_controller_component PUBLIC passid_dds passid_wbc
  passid_planner_core passid_planner_inprocess passid_wbc_messages)

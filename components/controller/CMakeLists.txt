# passid_controller_component: the controller as a DDS component, a thin adapter around
# control::ControlCycle (state + references in; torque, tank state and status out; parameters).
add_library(passid_controller_component
  src/controller_component.cpp
  src/controller_parameters.cpp)
add_library(passid::controller ALIAS passid_controller_component)
target_include_directories(passid_controller_component PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_controller_component PUBLIC passid::control passid::dds
  passid::wbc_messages)

# passid_control: the DDS-free controller core: the control cycle (supervisor, plan adoption,
# gain ramps, bad states, the controller step) behind a plant port.
add_library(passid_control
  src/force_contact_supervisor.cpp
  src/sole_tracker.cpp
  src/gain_ramps.cpp
  src/control_cycle.cpp)
add_library(passid::control ALIAS passid_control)
target_include_directories(passid_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_control PUBLIC passid::wbc passid::scenario passid::dynamics
  passid::estimation)

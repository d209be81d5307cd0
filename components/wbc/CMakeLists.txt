# passid_wbc: tasks, contacts, the energy tank and the passive QP controller (DDS-free).
add_library(passid_wbc
  src/motion_task.cpp
  src/tasks.cpp
  src/contact.cpp
  src/force_task.cpp
  src/energy_tank.cpp
  src/controller.cpp
  src/controller_config.cpp
  src/reference_timeline.cpp
  src/contact_loss_detector.cpp)
add_library(passid::wbc ALIAS passid_wbc)
target_include_directories(passid_wbc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_wbc PUBLIC passid::dynamics passid::qp passid::config)

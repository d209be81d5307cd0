# passid_inprocess: a scenario run in one process: the Bullet plant, the plan, the control cycle.
add_library(passid_inprocess
  src/run_inprocess.cpp)
add_library(passid::inprocess ALIAS passid_inprocess)
target_include_directories(passid_inprocess PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_inprocess PUBLIC passid::sim_bridge_core passid::control
  passid::passivity_monitor_core
  passid::planning passid::run_analysis passid::scenario)

# passid_planner_core: scenario files and scripted reference timelines (DDS-free).
# passid_planner_inprocess: the force-contact scenario run in one process on the Bullet plant.
find_package(yaml-cpp REQUIRED)

add_library(passid_planner_core
  src/scenario.cpp
  src/scripted_timeline.cpp
  src/force_contact_supervisor.cpp
  src/run_analysis.cpp)
add_library(passid::planner_core ALIAS passid_planner_core)
target_include_directories(passid_planner_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/sim_bridge/include)  # run_analysis.hpp: RunSamples (header only)
target_link_libraries(passid_planner_core PUBLIC passid_wbc passid_dynamics yaml-cpp)

# The plant comes from the top-level sim_bridge folder, added after components/: the target is
# resolved by name at generation.
add_library(passid_planner_inprocess src/run_inprocess.cpp)
add_library(passid::planner_inprocess ALIAS passid_planner_inprocess)
target_link_libraries(passid_planner_inprocess PUBLIC passid_planner_core passid_sim_bridge_core)


# The planner component (DDS adapter) joins when the DDS runtime is built.
if(NOT PASSID_COMPONENTS OR ("dds" IN_LIST PASSID_COMPONENTS AND "wbc_messages" IN_LIST PASSID_COMPONENTS))
  add_library(passid_planner_component src/planner_component.cpp)
  target_link_libraries(passid_planner_component PUBLIC passid_planner_core passid_dds
    passid_wbc_messages)
endif()

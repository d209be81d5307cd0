# passid_planner_core: scenario files and scripted reference timelines (DDS-free).
# passid_planner_inprocess: the force-contact scenario run in one process on the Bullet plant.
find_package(yaml-cpp REQUIRED)

add_library(passid_planner_core
  src/scenario.cpp
  src/scripted_timeline.cpp
  src/force_contact_supervisor.cpp
  src/run_analysis.cpp
  src/zmp_preview.cpp
  src/walk_plan.cpp
  src/walk_timeline.cpp
  src/tank_design.cpp
  src/scenario_controller.cpp)
add_library(passid::planner_core ALIAS passid_planner_core)
target_include_directories(passid_planner_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/sim_bridge/include)  # run_analysis.hpp: RunSamples (header only)
target_link_libraries(passid_planner_core PUBLIC passid_wbc passid_dynamics passid_planner_terrain
  yaml-cpp)

# The plant comes from the top-level sim_bridge folder, added after components/: the target is
# resolved by name at generation.
add_library(passid_planner_inprocess src/run_inprocess.cpp)
add_library(passid::planner_inprocess ALIAS passid_planner_inprocess)
target_link_libraries(passid_planner_inprocess PUBLIC passid_planner_core passid_sim_bridge_core
  passid_passivity_monitor_core)


# The planner component (DDS adapter) joins when the DDS runtime is built.
if(NOT PASSID_COMPONENTS OR ("dds" IN_LIST PASSID_COMPONENTS AND "wbc_messages" IN_LIST PASSID_COMPONENTS))
  add_library(passid_planner_component src/planner_component.cpp src/walk_plan_messages.cpp)
  target_link_libraries(passid_planner_component PUBLIC passid_planner_core passid_dds
    passid_wbc_messages)
endif()

# passid_planner_terrain: the OctoMap terrain map (terrain_map.hpp). It uses scenario.hpp's
# ScenarioBody/ScenarioError header-only (and the header-only contact_loss_detector.hpp that
# scenario.hpp includes), so it does not link passid_planner_core, which may link it.
find_package(octomap REQUIRED)
add_library(passid_planner_terrain STATIC src/terrain_map.cpp)
add_library(passid::planner_terrain ALIAS passid_planner_terrain)
target_include_directories(passid_planner_terrain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/components/wbc/include)
target_include_directories(passid_planner_terrain SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(passid_planner_terrain PUBLIC ${OCTOMAP_LIBRARIES} Eigen3::Eigen yaml-cpp)

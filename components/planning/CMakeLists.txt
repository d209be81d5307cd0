# passid_planning: the scripted timeline, the walking pattern generator (footsteps, ZMP preview,
# walk timeline), the walk's tank design and the OctoMap terrain (DDS-free).
add_library(passid_planning
  src/scripted_timeline.cpp
  src/zmp_preview.cpp
  src/walk_plan.cpp
  src/walk_timeline.cpp
  src/walk_posture.cpp
  src/tank_design.cpp
  src/terrain_map.cpp
  src/scenario_plan.cpp)
add_library(passid::planning ALIAS passid_planning)
target_include_directories(passid_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(passid_planning SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(passid_planning PUBLIC passid::scenario passid::wbc passid::dynamics
  PRIVATE ${OCTOMAP_LIBRARIES})

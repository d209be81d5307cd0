# The OctoMap terrain map of the planner bridge (real octomap, no mocks).
if(NOT TARGET passid_planner_terrain)
  return()
endif()
passid_add_test(test_terrain_map SOURCES test_terrain_map.cpp LIBS passid_planner_terrain)

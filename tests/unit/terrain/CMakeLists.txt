# The OctoMap terrain map of the planning library (real octomap, no mocks).
passid_add_test(test_terrain_map SOURCES test_terrain_map.cpp LIBS passid::planning)

# passid_scenario: a scenario file (config/scenarios/*.yaml) and its --set overrides, typed.
add_library(passid_scenario
  src/scenario.cpp)
add_library(passid::scenario ALIAS passid_scenario)
target_include_directories(passid_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_scenario PUBLIC passid::config passid::wbc Eigen3::Eigen)

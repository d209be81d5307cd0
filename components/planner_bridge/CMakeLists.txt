# passid_planner_component: the planner as a DDS component (the one planner: it plans the
# scenario and sends the plan; external plans and walks are validated and republished).
add_library(passid_planner_component
  src/planner_component.cpp
  src/walk_plan_messages.cpp)
add_library(passid::planner_bridge ALIAS passid_planner_component)
target_include_directories(passid_planner_component PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_planner_component PUBLIC passid::planning passid::scenario
  passid::dds passid::wbc_messages)

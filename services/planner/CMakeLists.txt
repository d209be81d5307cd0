passid_add_service(passid-planner main.cpp LIBS passid_planner_component)

passid_add_service(passid-sim main.cpp LIBS passid_sim_component)

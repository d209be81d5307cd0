# passid-monitor: the passivity monitor component (components/passivity_monitor).
passid_add_service(passid-monitor main.cpp LIBS passid_passivity_monitor)

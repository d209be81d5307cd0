#Unit and closed - loop tests of components / wbc.
passid_add_test(test_wbc SOURCES test_closed_loop.cpp LIBS passid_wbc)

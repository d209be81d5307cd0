# Unit tests of passid_qp: correctness (random KKT, textbook optima, edge cases) and allocations.
passid_add_test(test_qp SOURCES test_random_kkt.cpp LIBS passid_qp)

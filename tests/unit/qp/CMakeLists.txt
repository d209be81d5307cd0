# Unit tests of passid_qp: correctness (random KKT, textbook optima, edge cases, warm start) and a
# separate binary that replaces malloc / operator new to check that solve() does not allocate.
passid_add_test(test_qp SOURCES test_random_kkt.cpp test_textbook.cpp test_edge_cases.cpp
  test_warm_start.cpp test_degenerate.cpp test_active_set_factor.cpp LIBS passid::qp)
passid_add_test(test_qp_alloc SOURCES test_no_allocation.cpp LIBS passid::qp)

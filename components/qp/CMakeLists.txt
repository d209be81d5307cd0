# passid_qp: dense convex QP solver (dual active set, Goldfarb-Idnani family) for the control loop.
add_library(passid_qp
  src/status.cpp
  src/validate.cpp
  src/equality_reduction.cpp
  src/active_set_factor.cpp
  src/row_store.cpp
  src/solver.cpp)
add_library(passid::qp ALIAS passid_qp)
target_include_directories(passid_qp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_qp PUBLIC Eigen3::Eigen)

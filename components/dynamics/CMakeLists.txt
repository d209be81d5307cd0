# passid_dynamics: the robot model from URDF and the rigid-body algorithms (Eigen, urdfdom).
add_library(passid_dynamics
  src/model.cpp
  src/urdf_loader.cpp
  src/data.cpp
  src/kinematics.cpp
  src/rnea.cpp
  src/crba.cpp
  src/centroidal.cpp
  src/energy.cpp
  src/configuration.cpp
  src/forward_dynamics.cpp
  src/cycle.cpp)
add_library(passid::dynamics ALIAS passid_dynamics)
target_include_directories(passid_dynamics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_dynamics PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2)
# Eigen's data layout must match in every user of the library (see the top-level flags).
target_compile_definitions(passid_dynamics PUBLIC EIGEN_UNALIGNED_VECTORIZE=0)

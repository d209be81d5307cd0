# Tests of passid::view's parts: the CSV reader of a replay, the run folder's robot description,
# the robot's poses against an independent forward kinematics (urdfdom + Eigen), the web server.
passid_add_test(test_view SOURCES test_csv_table.cpp test_robot_scene.cpp test_web_server.cpp
  test_world_bodies.cpp
  LIBS passid::view passid::cli urdfdom::urdfdom_model Boost::headers)

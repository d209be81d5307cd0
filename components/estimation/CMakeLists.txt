# passid_estimation: the floating base's pose and twist from the robot's own sensors (IMU, joint
# encoders, feet F/T), DDS-free.
add_library(passid_estimation
  src/estimator_settings.cpp
  src/base_estimator.cpp)
add_library(passid::estimation ALIAS passid_estimation)
target_include_directories(passid_estimation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_estimation PUBLIC passid::dynamics passid::config)

# passid_sim_bridge_core: the DDS-free Bullet plant of TALOS (double-precision btMultiBody).

# The plant is built from passid::dynamics models: without that component (PASSID_COMPONENTS
# filter) there is nothing to build here.
if(NOT TARGET passid_dynamics)
  message(STATUS "sim_bridge: skipped (components/dynamics is not part of this build)")
  return()
endif()

#
# Debian's libbullet-dev ships a float and a double build side by side. Only the config file
# BulletConfig-float64.cmake describes the double one; plain find_package(Bullet) silently
# picks the float build, and mixing the two corrupts memory.
find_package(Bullet REQUIRED CONFIG CONFIGS BulletConfig-float64.cmake)
if(NOT BULLET_DEFINITIONS MATCHES "BT_USE_DOUBLE_PRECISION")
  message(FATAL_ERROR "sim_bridge: ${Bullet_CONFIG} is not the double-precision Bullet build")
endif()

# The config file gives paths relative to BULLET_ROOT_DIR and no imported targets.
set(passid_bullet_include_dir ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
set(passid_bullet_libraries "")
foreach(lib BulletDynamics BulletCollision LinearMath)
  if(NOT "${lib}-float64" IN_LIST BULLET_LIBRARIES)
    message(FATAL_ERROR "sim_bridge: ${lib}-float64 is not among Bullet's libraries")
  endif()
  find_library(PASSID_BULLET_${lib}_LIBRARY NAMES ${lib}-float64
    PATHS ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS} NO_DEFAULT_PATH REQUIRED)
  list(APPEND passid_bullet_libraries ${PASSID_BULLET_${lib}_LIBRARY})
endforeach()

find_package(yaml-cpp REQUIRED)

add_library(passid_sim_bridge_core
  src/multibody_builder.cpp
  src/robot_geometry.cpp
  src/plant_config.cpp
  src/plant.cpp
  src/plant_colliders.cpp
  src/plant_world.cpp
  src/plant_sensors.cpp)
add_library(passid::sim_bridge_core ALIAS passid_sim_bridge_core)
target_include_directories(passid_sim_bridge_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(passid_sim_bridge_core SYSTEM PUBLIC ${passid_bullet_include_dir})
# PUBLIC: every translation unit that sees a Bullet header must agree on btScalar.
target_compile_definitions(passid_sim_bridge_core PUBLIC BT_USE_DOUBLE_PRECISION)
target_link_libraries(passid_sim_bridge_core PUBLIC passid_dynamics ${passid_bullet_libraries}
  PRIVATE urdfdom::urdfdom_model yaml-cpp)

# The component (DDS adapter) joins when the DDS runtime and the scenario loader are built.
if(TARGET passid_dds AND TARGET passid_planner_core AND TARGET passid_wbc_messages)
  add_library(passid_sim_component src/sim_component.cpp)
  target_link_libraries(passid_sim_component PUBLIC passid_sim_bridge_core passid_dds
    PRIVATE passid_planner_core passid_planner_inprocess passid_wbc_messages)
endif()

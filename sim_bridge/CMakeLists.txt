# passid_sim_bridge_core: the DDS-free Bullet plant of TALOS (double-precision btMultiBody) and
# the plant configuration of a scenario; passid_sim_component: the plant as a DDS component.

# Bullet (found at the top) must be its double build; its config file gives paths relative to
# BULLET_ROOT_DIR and no imported targets.
if(NOT BULLET_DEFINITIONS MATCHES "BT_USE_DOUBLE_PRECISION")
  message(FATAL_ERROR "sim_bridge: ${Bullet_CONFIG} is not the double-precision Bullet build")
endif()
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

add_library(passid_sim_bridge_core
  src/multibody_builder.cpp
  src/robot_geometry.cpp
  src/plant_config.cpp
  src/scenario_plant_config.cpp
  src/plant.cpp
  src/plant_colliders.cpp
  src/plant_world.cpp
  src/plant_sensors.cpp
  src/actuator_model.cpp)
add_library(passid::sim_bridge_core ALIAS passid_sim_bridge_core)
target_include_directories(passid_sim_bridge_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(passid_sim_bridge_core SYSTEM PUBLIC ${passid_bullet_include_dir})
# PUBLIC: every translation unit that sees a Bullet header must agree on btScalar.
target_compile_definitions(passid_sim_bridge_core PUBLIC BT_USE_DOUBLE_PRECISION)
target_link_libraries(passid_sim_bridge_core PUBLIC passid::dynamics passid::scenario
  passid::config ${passid_bullet_libraries} PRIVATE urdfdom::urdfdom_model)

add_library(passid_sim_component src/sim_component.cpp)
add_library(passid::sim_component ALIAS passid_sim_component)
target_link_libraries(passid_sim_component PUBLIC passid::sim_bridge_core passid::dds
  PRIVATE passid::wbc_messages passid::quantile)

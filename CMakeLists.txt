# passid: passive inverse-dynamics whole-body control for TALOS, one build for everything.
cmake_minimum_required(VERSION 3.25)
project(passid VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "Passive inverse-dynamics whole-body controller for the TALOS humanoid")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(PASSID_BUILD_TESTS "Build the unit and integration tests" ON)
option(PASSID_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(PASSID_NATIVE "Tune for this machine's CPU (-march=native)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(PASSID_NATIVE)
  # AVX-512 buys nothing on 3x3 blocks and trips GCC 12 false -Wmaybe-uninitialized in Eigen;
  # Eigen's unaligned vectorization of 3-vectors trips GCC 12 -Warray-bounds, and is not faster.
  add_compile_options(-march=native -mno-avx512f)
  add_compile_definitions(EIGEN_UNALIGNED_VECTORIZE=0)
endif()
# Release: -O3 with NDEBUG; Eigen's own asserts stay off in the hot path.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

include(GNUInstallDirs)
# Where the TALOS model and the reference data live, for tests and tools (the source tree; an
# installed passid finds its own copy under share/passid, see components/config/README.md).
set(PASSID_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/config)
set(PASSID_REFERENCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared/reference)
set(PASSID_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/passid)

# Every dependency, found once, here.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)  # the URDF loader checks every number in the XML itself
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(octomap REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Beast and Asio (header-only): passid view's server
find_program(FASTDDSGEN fastddsgen REQUIRED)
# Debian's libbullet-dev ships a float and a double build side by side. Only the config file
# BulletConfig-float64.cmake describes the double one; plain find_package(Bullet) silently
# picks the float build, and mixing the two corrupts memory (sim_bridge/CMakeLists.txt).
find_package(Bullet REQUIRED CONFIG CONFIGS BulletConfig-float64.cmake)
if(PASSID_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(CycloneDDS QUIET)  # tests/interop only (an external DDS tool)
  find_program(PASSID_CYCLONE_IDLC idlc)
endif()
if(PASSID_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# The libraries, bottom to top (arrows point down only; tests/layering checks the includes).
add_subdirectory(idl)                          # passid::msgs (generated DDS types)
add_subdirectory(components/config)            # passid::config
add_subdirectory(components/dynamics)          # passid::dynamics
add_subdirectory(components/qp)                # passid::qp
add_subdirectory(components/wbc)               # passid::wbc
add_subdirectory(components/scenario)          # passid::scenario
add_subdirectory(components/estimation)        # passid::estimation
add_subdirectory(components/planning)          # passid::planning
add_subdirectory(components/control)           # passid::control
add_subdirectory(components/run_analysis)      # passid::run_analysis, passid::quantile
add_subdirectory(components/dds)               # passid::dds
add_subdirectory(components/wbc_messages)      # passid::wbc_messages
add_subdirectory(components/passivity_monitor) # passid::passivity_monitor(_core)
add_subdirectory(sim_bridge)                   # passid::sim_bridge_core, passid::sim_component
add_subdirectory(components/controller)        # passid::controller
add_subdirectory(components/planner_bridge)    # passid::planner_bridge
add_subdirectory(components/inprocess)         # passid::inprocess
add_subdirectory(services)                     # passid::cli and the executables

if(PASSID_BUILD_TESTS OR PASSID_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Install: executables, config/, the plot script and the systemd units; CPack makes a .deb.
install(DIRECTORY config/ DESTINATION ${PASSID_DATA_INSTALL_DIR}/config)
install(PROGRAMS services/plot/plot_run.py DESTINATION ${PASSID_DATA_INSTALL_DIR}/plot)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME passid)
set(CPACK_PACKAGE_CONTACT "passid maintainers <passid@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # passid_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)   # Depends: from the executables' shared libraries
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-matplotlib")  # passid run's plots
set(CPACK_DEBIAN_PACKAGE_SECTION science)
include(CPack)

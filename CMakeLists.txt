# passid: passive inverse-dynamics whole-body control for TALOS, one build for everything.
cmake_minimum_required(VERSION 3.25)
project(passid VERSION 0.1.0 LANGUAGES CXX)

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

# Where the TALOS model and the reference data live, for tests and tools.
set(PASSID_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/config)
set(PASSID_REFERENCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared/reference)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# The DDS types (idl/) join when the DDS runtime does.
if(NOT PASSID_COMPONENTS OR "dds" IN_LIST PASSID_COMPONENTS)
  add_subdirectory(idl)
endif()
add_subdirectory(components)
foreach(part sim_bridge services)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

if(PASSID_BUILD_TESTS OR PASSID_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()

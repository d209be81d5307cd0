# Unit tests, one folder per library; each folder with a CMakeLists.txt joins.
# passid_add_test(<name> SOURCES ... LIBS ...): a GoogleTest binary registered with ctest.
function(passid_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PASSID_CONFIG_DIR="${PASSID_CONFIG_DIR}" PASSID_REFERENCE_DIR="${PASSID_REFERENCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB passid_unit_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT passid_unit_dirs)
foreach(dir ${passid_unit_dirs})
  get_filename_component(name ${dir} NAME)
  if(PASSID_COMPONENTS AND NOT name IN_LIST PASSID_COMPONENTS)
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# Every library under components/ is its own target; each folder with a CMakeLists.txt joins.
file(GLOB passid_component_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT passid_component_dirs)
foreach(dir ${passid_component_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

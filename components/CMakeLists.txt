# Every library under components/ is its own target; each folder with a CMakeLists.txt joins
# (PASSID_COMPONENTS, a list of folder names, restricts the build to some of them).
set(PASSID_COMPONENTS "" CACHE STRING "Build only these components (empty: all)")
file(GLOB passid_component_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT passid_component_dirs)
foreach(dir ${passid_component_dirs})
  get_filename_component(name ${dir} NAME)
  if(PASSID_COMPONENTS AND NOT name IN_LIST PASSID_COMPONENTS)
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

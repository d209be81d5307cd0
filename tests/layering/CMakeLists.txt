# The folders' include rules (check_layering.py): a forbidden include or a folder cycle fails.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${PROJECT_SOURCE_DIR})

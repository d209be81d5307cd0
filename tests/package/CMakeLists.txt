# Install and package: cmake --install into a scratch prefix, CPack's .deb (file list, Depends,
# extracted into a scratch root), `passid --version` and `passid model inspect` from both.
add_test(NAME package_install_and_deb
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${PROJECT_BINARY_DIR})
set_tests_properties(package_install_and_deb PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# The page of `passid view` in Debian's headless Chromium, driven by view_page.mjs (puppeteer-core
# from the page's own npm packages), against real runs over DDS.
find_program(PASSID_NODE_EXE node)
add_executable(test_view_page test_view_page.cpp)
target_link_libraries(test_view_page PRIVATE passid::cli Boost::headers GTest::gtest GTest::gtest_main)
target_compile_definitions(test_view_page PRIVATE PASSID_CONFIG_DIR="${PASSID_CONFIG_DIR}"
  PASSID_SERVICES_DIR="${PROJECT_BINARY_DIR}/services" PASSID_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PASSID_NODE="${PASSID_NODE_EXE}" PASSID_CHROMIUM="/usr/bin/chromium"
  PASSID_WEB_MODULES="${PROJECT_BINARY_DIR}/services/view/web/node_modules")
add_dependencies(test_view_page passid passid-sim passid-controller passid-planner passid-monitor)
gtest_discover_tests(test_view_page DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

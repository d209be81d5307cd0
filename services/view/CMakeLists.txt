# passid::view: `passid view`'s server (Boost.Beast, header-only) and the page it serves, built
# with npm (the committed package-lock.json) and esbuild into build/services/view/web/dist.
add_library(passid_view
  src/web_server.cpp
  src/view_messages.cpp
  src/robot_scene.cpp
  src/world_bodies.cpp
  src/csv_table.cpp
  src/live_view.cpp
  src/replay_view.cpp
  src/view_command.cpp)
add_library(passid::view ALIAS passid_view)
target_include_directories(passid_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_view PUBLIC passid::cli passid::dds passid::dynamics passid::msgs
  CLI11::CLI11 nlohmann_json::nlohmann_json
  PUBLIC passid::sim_bridge_core PRIVATE passid::wbc_messages passid::wbc passid::config Boost::headers)
set(passid_web_build ${CMAKE_CURRENT_BINARY_DIR}/web)
target_compile_definitions(passid_view PRIVATE PASSID_VIEW_BUILD_WEB_DIR="${passid_web_build}/dist")

find_program(PASSID_NPM npm REQUIRED)
set(passid_web_src ${CMAKE_CURRENT_SOURCE_DIR}/web)
add_custom_command(OUTPUT ${passid_web_build}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${passid_web_build}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${passid_web_src}/package.json
    ${passid_web_src}/package-lock.json ${passid_web_build}/
  COMMAND ${PASSID_NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${passid_web_build}
  DEPENDS ${passid_web_src}/package.json ${passid_web_src}/package-lock.json
  COMMENT "npm ci: the page's packages (services/view/web/package-lock.json)")
file(GLOB passid_web_sources CONFIGURE_DEPENDS ${passid_web_src}/src/*.js)
set(passid_web_dist ${passid_web_build}/dist)
add_custom_command(
  OUTPUT ${passid_web_dist}/view.js ${passid_web_dist}/index.html ${passid_web_dist}/view.css
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${passid_web_build}/node_modules
    ${passid_web_build}/node_modules/.bin/esbuild ${passid_web_src}/src/main.js --bundle
    --format=esm --minify --log-level=warning --outfile=${passid_web_dist}/view.js
  COMMAND ${CMAKE_COMMAND} -E copy ${passid_web_src}/index.html ${passid_web_src}/view.css
    ${passid_web_dist}/
  DEPENDS ${passid_web_sources} ${passid_web_src}/index.html ${passid_web_src}/view.css
    ${passid_web_build}/node_modules/.package-lock.json
  COMMENT "esbuild: passid view's page")
add_custom_target(passid_view_page ALL
  DEPENDS ${passid_web_dist}/view.js ${passid_web_dist}/index.html ${passid_web_dist}/view.css)
install(DIRECTORY ${passid_web_dist}/ DESTINATION ${PASSID_DATA_INSTALL_DIR}/view)

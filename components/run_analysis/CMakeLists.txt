# passid_run_analysis: per-cycle samples of a run and their summary (force RMS, contact loss,
# tank, passivity, walk figures, step times); passid_quantile: the quantile alone (header only).
add_library(passid_quantile INTERFACE)
add_library(passid::quantile ALIAS passid_quantile)
target_include_directories(passid_quantile INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_library(passid_run_analysis
  src/run_analysis.cpp)
add_library(passid::run_analysis ALIAS passid_run_analysis)
target_include_directories(passid_run_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_run_analysis PUBLIC passid::scenario passid::planning passid::wbc
  passid::quantile)

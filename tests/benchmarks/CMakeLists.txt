# Google Benchmark binaries; each writes JSON (see tests/benchmarks/README.md).
# passid_add_benchmark(<name> LIBS ...): builds <name>.cpp.
function(passid_add_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE PASSID_CONFIG_DIR="${PASSID_CONFIG_DIR}")
endfunction()

passid_add_benchmark(bench_dynamics passid::dynamics)
passid_add_benchmark(bench_qp passid::qp)
passid_add_benchmark(bench_sim passid::sim_bridge_core passid::dynamics)
passid_add_benchmark(bench_controller passid::wbc passid::estimation)
target_include_directories(bench_controller PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/wbc)
passid_add_benchmark(bench_walk passid::inprocess)
passid_add_benchmark(bench_view passid::view)
add_executable(bench_dds bench_dds.cpp)  # its own main: it is also the echo process
target_link_libraries(bench_dds PRIVATE passid::dds passid::cli benchmark::benchmark)

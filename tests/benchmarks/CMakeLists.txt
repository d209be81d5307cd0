#Google Benchmark binaries; each writes JSON(see tests / benchmarks / README.md).
find_package(benchmark REQUIRED)

#passid_add_benchmark(<name> LIBS...) : builds < name>.cpp when it exists.
    function(passid_add_benchmark name)
        cmake_parse_arguments(B
                              ""
                              ""
                              "LIBS" ${ARGN}) if (NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR} /
                                                  ${name}.cpp) return () endif() foreach (lib ${
            B_LIBS}) if (lib MATCHES "^passid_" AND NOT TARGET ${lib}) return () #its component is
    not part of this build(PASSID_COMPONENTS) endif() endforeach() add_executable(
        ${name} ${name}.cpp) target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark)
        target_compile_definitions(${name} PRIVATE PASSID_CONFIG_DIR = "${PASSID_CONFIG_DIR}")
            endfunction()

                passid_add_benchmark(bench_dynamics LIBS passid_dynamics)
                    passid_add_benchmark(bench_qp LIBS passid_qp)
                        passid_add_benchmark(bench_sim LIBS passid_sim_bridge_core passid_dynamics)
                            passid_add_benchmark(bench_controller LIBS passid_wbc) if (
                                TARGET bench_controller)
                                target_include_directories(bench_controller PRIVATE ${
                                                               CMAKE_SOURCE_DIR} /
                                                           tests / unit / wbc)
                                    endif() if (TARGET passid_dds AND EXISTS ${
                                                    CMAKE_CURRENT_SOURCE_DIR} /
                                                bench_dds.cpp)
                                        add_executable(bench_dds bench_dds.cpp) #its own main
    : it is also the echo process
      target_link_libraries(bench_dds PRIVATE passid_dds benchmark::benchmark) endif()

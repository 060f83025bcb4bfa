# Google Benchmark programs: speed only, never run by ctest. Run e.g. build/bin/bench_ShellNewton.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${bench_sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(bench_${name} ${source})
    target_link_libraries(bench_${name} PRIVATE ShellMuscle::opensim shellmuscle_support
                                                ShellMuscle::controllers benchmark::benchmark)
    target_compile_definitions(bench_${name} PRIVATE ${SHELLMUSCLE_TEST_DEFINES})
endforeach()

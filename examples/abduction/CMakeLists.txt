# abduction: the inverse controller moving the reduced default shoulder (seven generated surface
# muscles) through a scapular-plane abduction and the ABD01 trial; see README.md.
add_executable(abduction main.cpp)
target_link_libraries(abduction PRIVATE ShellMuscle::controllers ShellMuscle::bodies shellmuscle_example_cli)
target_compile_definitions(abduction PRIVATE
    SHELLMUSCLE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

if(SHELLMUSCLE_BUILD_TESTS)
    # Smoke run: 0.1 s of the abduction headless, writing CSV, .sto and .vtp (the rows are in
    # verify.abduction).
    add_test(NAME example.abduction
             COMMAND abduction --end 0.1 --vtp-frames 1 --no-trc
                     --out ${CMAKE_CURRENT_BINARY_DIR}/smoke_abduction)
    set_tests_properties(example.abduction PROPERTIES TIMEOUT ${SHELLMUSCLE_SLOW_EXAMPLE_TIMEOUT} LABELS slow
        ENVIRONMENT "SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache"
        FIXTURES_REQUIRED default_muscle_cache)
endif()

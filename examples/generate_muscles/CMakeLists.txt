# shellmuscle-generate-muscles: generates the default model's surface muscles and writes .vtp files.
add_executable(shellmuscle-generate-muscles main.cpp)
target_link_libraries(shellmuscle-generate-muscles PRIVATE ShellMuscle::bodies shellmuscle_app shellmuscle_example_cli)
install(TARGETS shellmuscle-generate-muscles RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(SHELLMUSCLE_BUILD_TESTS)
    add_test(NAME example.generate_muscles
             COMMAND shellmuscle-generate-muscles --out ${CMAKE_CURRENT_BINARY_DIR}/smoke_muscles)
    # Fills the build's muscle cache once; the tests that load the default muscles from it
    # require this fixture, so they neither generate them again nor race for the cache file.
    set_tests_properties(example.generate_muscles PROPERTIES TIMEOUT ${SHELLMUSCLE_SLOW_EXAMPLE_TIMEOUT} LABELS slow
        ENVIRONMENT "SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache"
        FIXTURES_SETUP default_muscle_cache)
endif()

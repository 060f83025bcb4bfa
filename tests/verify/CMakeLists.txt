# shellmuscle-verify: the verification program. Every *Checks.cpp here registers checks of a suite.
file(GLOB check_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Checks.cpp)
add_executable(shellmuscle-verify main.cpp VerifyRegistry.cpp ${check_sources})
target_link_libraries(shellmuscle-verify PRIVATE ShellMuscle::opensim ShellMuscle::controllers
                                                 shellmuscle_support shellmuscle_example_cli)
target_compile_definitions(shellmuscle-verify PRIVATE
    SHELLMUSCLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHELLMUSCLE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
install(TARGETS shellmuscle-verify RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(SHELLMUSCLE_BUILD_TESTS)
    # Suites with registered checks; add a suite here when its first *Checks.cpp lands.
    set(SHELLMUSCLE_VERIFY_SUITES shells fibres skeleton tracking wrapping)
    foreach(suite ${SHELLMUSCLE_VERIFY_SUITES})
        add_test(NAME verify.${suite} COMMAND shellmuscle-verify ${suite})
        set_tests_properties(verify.${suite} PROPERTIES TIMEOUT 900)
    endforeach()
    # The end-to-end abduction of issue 6 is its own suite, "abduction", not a ctest: it passes on
    # the current muscles but takes about 22 minutes on 2 cores (hard muscle solves take thousands
    # of Newton iterations; docs/controllers.md). Run it by hand:
    # `SHELLMUSCLE_CACHE_DIR=build/muscle_cache shellmuscle-verify abduction`.
    # The generation suite as two ctests: the default model's rows (76) on the muscles the
    # fixture generated into the build's cache, and the imported thoracoscapular muscles' rows
    # (192; skipped with a note without ../shared/data), generated on first use into the same
    # cache (about 3 minutes on 2 cores from a clean build; docs/generation.md).
    add_test(NAME verify.generation_default
             COMMAND shellmuscle-verify --quick --check default_muscles generation)
    set_tests_properties(verify.generation_default PROPERTIES TIMEOUT 900
        ENVIRONMENT "SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache"
        FIXTURES_REQUIRED default_muscle_cache)
    add_test(NAME verify.generation_thoracoscapular
             COMMAND shellmuscle-verify --quick --check thoracoscapular_muscles generation)
    set_tests_properties(verify.generation_thoracoscapular PROPERTIES TIMEOUT 900
        ENVIRONMENT "SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache")
endif()

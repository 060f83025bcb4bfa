# shellmuscle-verify: the verification program. Every *Checks.cpp here registers checks of a suite.
file(GLOB check_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Checks.cpp)
add_executable(shellmuscle-verify main.cpp VerifyRegistry.cpp ${check_sources})
target_link_libraries(shellmuscle-verify PRIVATE ShellMuscle::shellmuscle ShellMuscle::bodies
                                                 ShellMuscle::controllers)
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
    # The end-to-end abduction of issue 6 (3 s, about 2 min): it reads the default muscles from the
    # build's cache, filled once by the example.generate_muscles fixture.
    add_test(NAME verify.abduction COMMAND shellmuscle-verify abduction)
    set_tests_properties(verify.abduction PROPERTIES TIMEOUT 900
        ENVIRONMENT "SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache"
        FIXTURES_REQUIRED default_muscle_cache)
    # The generation suite is not a ctest yet: 5 of its 76 rows fail on the default muscles
    # (subscapularis penetration and settling, infraspinatus and anterior deltoid curvature; see
    # issue 7 and docs/generation.md), more on the imported thoracoscapular muscles. Run it by hand
    # with `shellmuscle-verify --quick generation`; register it here (with
    # SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache) once every row passes.
endif()

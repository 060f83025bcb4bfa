# shellmuscle-verify: the verification program. Every *Checks.cpp here registers checks of a suite.
file(GLOB check_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Checks.cpp)
add_executable(shellmuscle-verify main.cpp VerifyRegistry.cpp ThoracoscapularMuscles.cpp
                                  ${check_sources})
target_link_libraries(shellmuscle-verify PRIVATE ShellMuscle::opensim ShellMuscle::controllers
                                                 shellmuscle_support shellmuscle_example_cli)
# the trials suite's rows against an IK solution read it through the command's .mot support
if(TARGET shellmuscle_app)
    target_link_libraries(shellmuscle-verify PRIVATE shellmuscle_app)
    target_compile_definitions(shellmuscle-verify PRIVATE SHELLMUSCLE_VERIFY_HAS_APP)
endif()
target_compile_definitions(shellmuscle-verify PRIVATE
    SHELLMUSCLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHELLMUSCLE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    SHELLMUSCLE_FUZZ_SEED_DIR="${PROJECT_BINARY_DIR}/tests/fuzz/seeds")
install(TARGETS shellmuscle-verify RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(SHELLMUSCLE_BUILD_TESTS)
    # Suites with registered checks; add a suite here when its first *Checks.cpp lands. Labels
    # (tests/CMakeLists.txt): verify, or data for the suites with rows on ../shared/data.
    set(SHELLMUSCLE_VERIFY_SUITES shells fibres skeleton tracking wrapping)
    set(SHELLMUSCLE_VERIFY_DATA_SUITES skeleton tracking)
    foreach(suite ${SHELLMUSCLE_VERIFY_SUITES})
        add_test(NAME verify.${suite} COMMAND shellmuscle-verify ${suite})
        if(suite IN_LIST SHELLMUSCLE_VERIFY_DATA_SUITES)
            set_tests_properties(verify.${suite} PROPERTIES TIMEOUT 900 LABELS data)
        else()
            set_tests_properties(verify.${suite} PROPERTIES TIMEOUT 900 LABELS verify)
        endif()
    endforeach()
    # The end-to-end abduction (stepped muscles) and the stepping suite run the reduced shoulder on
    # the default muscles the fixture generated into the build's cache. The stepping suite's
    # --quick compares with the quasi-static scheme over the first 0.5 s of the abduction (the
    # whole 3 s without --quick: that reference run takes tens of minutes).
    add_test(NAME verify.abduction COMMAND shellmuscle-verify abduction)
    set_tests_properties(verify.abduction PROPERTIES TIMEOUT 900 LABELS verify
        ENVIRONMENT "SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache"
        FIXTURES_REQUIRED default_muscle_cache)
    add_test(NAME verify.stepping COMMAND shellmuscle-verify --quick stepping)
    set_tests_properties(verify.stepping PROPERTIES TIMEOUT 900 LABELS "data;slow"
        ENVIRONMENT "SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache"
        FIXTURES_REQUIRED default_muscle_cache)
    # The generation suite as two ctests: the default model's rows on the muscles the fixture
    # generated into the build's cache, and the imported thoracoscapular muscles' rows (they need
    # ../shared/data), generated on first use into the same cache.
    add_test(NAME verify.generation_default
             COMMAND shellmuscle-verify --quick --check default_muscles generation)
    set_tests_properties(verify.generation_default PROPERTIES TIMEOUT 900 LABELS verify
        ENVIRONMENT "SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache"
        FIXTURES_REQUIRED default_muscle_cache)
    add_test(NAME verify.generation_thoracoscapular
             COMMAND shellmuscle-verify --quick --check thoracoscapular_muscles generation)
    set_tests_properties(verify.generation_thoracoscapular PROPERTIES TIMEOUT 900
        LABELS "data;slow" ENVIRONMENT "SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache")
    # The robustness suite: a ctest per class of bad input (the programs of this build are run
    # with it), the NaN mid-run, the fuzz replays; the long run on the default muscles is slow.
    foreach(check bad_flag_type bad_flag_range non_finite_flag missing_file unwritable_output
                  malformed_file absurd_value help nan_mid_run fuzz_replay)
        add_test(NAME verify.robustness_${check}
                 COMMAND shellmuscle-verify --check ${check} robustness)
        set_tests_properties(verify.robustness_${check} PROPERTIES TIMEOUT 300 LABELS verify)
    endforeach()
    # the shellmuscle command's run stopped by a NaN runs on the default muscles' cache
    set_tests_properties(verify.robustness_nan_mid_run PROPERTIES
        ENVIRONMENT "SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache"
        FIXTURES_REQUIRED default_muscle_cache)
    # --quick: 15 s of the activity (the 60 s run takes about a minute on an idle machine)
    add_test(NAME verify.robustness_long_run
             COMMAND shellmuscle-verify --quick --check long_run robustness)
    set_tests_properties(verify.robustness_long_run PROPERTIES TIMEOUT 900 LABELS slow
        ENVIRONMENT "SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache"
        FIXTURES_REQUIRED default_muscle_cache)
    # The scenario suite's bookkeeping and moment-arm rows on the default muscles (the reverse
    # arthroplasty's seven and the transfers' three regenerated muscles go into the same cache: a
    # few minutes on a fresh cache). Its study rows (reduced_study, about fifteen minutes) and the
    # row that needs the free scapula (pending) run with `shellmuscle-verify scenarios`.
    add_test(NAME verify.scenarios
             COMMAND shellmuscle-verify --check bookkeeping --check rsa_moment_arm scenarios)
    set_tests_properties(verify.scenarios PROPERTIES TIMEOUT 1200 LABELS "verify;slow"
        ENVIRONMENT "SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache"
        FIXTURES_REQUIRED default_muscle_cache)
endif()

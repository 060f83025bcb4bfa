find_package(GTest REQUIRED)
include(GoogleTest)

# Paths the tests read: the repository's assets and the optional third-party data beside the checkout.
set(SHELLMUSCLE_TEST_DEFINES
    SHELLMUSCLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHELLMUSCLE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

# ctest labels: every test has exactly one of
#   unit    self-contained and quick (GoogleTest tests, the style check, short example runs)
#   verify  a suite of shellmuscle-verify that needs no third-party data
#   data    needs ../shared/data (skips without it, fails when CI=true); "data;slow" if also slow
#   slow    takes about half a minute or more on 2 cores, or builds a project
# and a TIMEOUT (s). E.g. `ctest -L unit`, `ctest -LE slow`, `ctest -L data`.
set(SHELLMUSCLE_UNIT_TIMEOUT 300)
set(SHELLMUSCLE_DATA_TIMEOUT 900)
# the instrumented build (ASan + UBSan) runs the tests several times slower: it gets more time, so
# that a slow test there is not counted as a failure
if(SHELLMUSCLE_SANITIZE)
    set(SHELLMUSCLE_UNIT_TIMEOUT 1800)
    set(SHELLMUSCLE_DATA_TIMEOUT 3600)
endif()

# GoogleTest tests that read ../shared/data, as a gtest filter per test executable ("*": all of
# them); they are labelled data, the others of the executable unit.
set(shellmuscle_data_tests_bodies_mesh_VtpReaderTest "VtpSharedData.*")
set(shellmuscle_data_tests_bodies_opensim_OpenSimKinematicsTest "OpenSimKinematicsSharedData.*")
set(shellmuscle_data_tests_bodies_opensim_OpenSimModelReaderTest "OpenSimModelReaderSharedData.*")
set(shellmuscle_data_tests_bodies_opensim_OpenSimShoulderImporterTest "*")
set(shellmuscle_data_tests_bodies_opensim_OpenSimMuscleAttachmentsTest
    "OpenSimMuscleAttachments.Thoracoscapular*")
set(shellmuscle_data_tests_bodies_opensim_ThoracoscapularGenerationTest "*")
set(shellmuscle_data_tests_bodies_skeleton_ShoulderModelTest
    "ShoulderModel.BuildsAndSettlesImportedOpenSimModels")
set(shellmuscle_data_tests_controllers_motion_ShoulderAbductionTest
    "ShoulderAbduction.MarkerTrialTargets")
set(shellmuscle_data_tests_controllers_motion_ShoulderLandmarksTest
    "ShoulderLandmarksFixture.RegistersAbd01ThoraxMarkers")
set(shellmuscle_data_tests_controllers_motion_TrcFileTest "TrcFile.Abd01*")
set(shellmuscle_data_tests_controllers_app_MotMarkersTest "*")
set(shellmuscle_data_tests_controllers_activities_UeAdlJointAnglesTest "*")
set(shellmuscle_data_tests_controllers_app_ShellmuscleCommandTest
    "ShellmuscleCommand.*Osim*:ShellmuscleCommand.RunTrialOnTheFreeGirdle")
set(shellmuscle_data_tests_controllers_study_ScenarioStudyTrialTest "*")
set(shellmuscle_data_tests_controllers_activities_FullShoulderTrialRunTest "*")
# Test executables whose data tests are also slow (each generates muscles or tracks a trial for
# tens of seconds).
set(SHELLMUSCLE_SLOW_DATA_TESTS bodies_opensim_ThoracoscapularGenerationTest
    controllers_activities_FullShoulderTrialRunTest)

# Test executables that build the default model: they read the muscles the fixture generated into
# the build's cache.
set(SHELLMUSCLE_MUSCLE_CACHE_TESTS controllers_app_ShellmuscleCommandTest
    controllers_app_MotMarkersTest controllers_inverse_FullShoulderJointTest
    controllers_study_ScenarioStudyTrialTest controllers_activities_FullShoulderTrialRunTest)

# One executable per test file (tests/<folder>/<layer>/<Name>Test.cpp), so that a test file can be
# built and run on its own; ctest names are <folder>.<layer>.<Suite>.<Test>.
function(shellmuscle_add_tests folder layer)
    file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/${layer}/*Test.cpp)
    foreach(source ${test_sources})
        get_filename_component(test_name ${source} NAME_WE)
        set(target ${folder}_${layer}_${test_name})
        add_executable(${target} ${source})
        target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
        target_compile_definitions(${target} PRIVATE ${SHELLMUSCLE_TEST_DEFINES})
        target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
        set(discover DISCOVERY_MODE PRE_TEST TEST_PREFIX "${folder}.${layer}." DISCOVERY_TIMEOUT 60)
        set(data_filter "${shellmuscle_data_tests_${target}}")
        if(data_filter STREQUAL "")
            gtest_discover_tests(${target} ${discover}
                                 PROPERTIES LABELS unit TIMEOUT ${SHELLMUSCLE_UNIT_TIMEOUT})
        else()
            gtest_discover_tests(${target} ${discover} TEST_FILTER "${data_filter}"
                                 TEST_LIST ${target}_DATA_TESTS
                                 PROPERTIES LABELS data TIMEOUT ${SHELLMUSCLE_DATA_TIMEOUT})
            if(target IN_LIST SHELLMUSCLE_SLOW_DATA_TESTS)
                # a second label cannot pass through gtest_discover_tests' PROPERTIES (the list
                # is flattened), so a script that ctest includes after the discovery adds it
                set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
                file(WRITE ${script} "set_tests_properties(\${${target}_DATA_TESTS} "
                                     "PROPERTIES LABELS \"data;slow\")\n")
                set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
            endif()
            if(NOT data_filter STREQUAL "*")
                gtest_discover_tests(${target} ${discover} TEST_FILTER "-${data_filter}"
                                     PROPERTIES LABELS unit TIMEOUT ${SHELLMUSCLE_UNIT_TIMEOUT})
            endif()
        endif()
        if(target IN_LIST SHELLMUSCLE_MUSCLE_CACHE_TESTS)
            # like the labels above, through a script that ctest includes after the discovery
            set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_cache.cmake)
            file(WRITE ${script}
                 "foreach(t IN LISTS ${target}_TESTS ${target}_DATA_TESTS)\n"
                 "  set_tests_properties(\${t} PROPERTIES ENVIRONMENT "
                 "\"SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache\" "
                 "FIXTURES_REQUIRED default_muscle_cache)\n"
                 "endforeach()\n")
            set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
        endif()
    endforeach()
endfunction()

# The core's tests link the core alone: they build and run without Simbody.
foreach(layer geometry material shell fields contact muscle generation io)
    shellmuscle_add_tests(shellmuscle ${layer} ShellMuscle::shellmuscle)
endforeach()
shellmuscle_add_tests(shellmuscle simbody ShellMuscle::simbody)
foreach(layer mesh distance model forces skeleton scenario)
    shellmuscle_add_tests(bodies ${layer} ShellMuscle::opensim shellmuscle_support)
endforeach()
shellmuscle_add_tests(bodies opensim ShellMuscle::opensim shellmuscle_support)
foreach(layer actuators motion inverse forward loop activities study)
    shellmuscle_add_tests(controllers ${layer} ShellMuscle::controllers shellmuscle_support)
endforeach()

# The shellmuscle command's library (controllers/app), built with the examples.
if(TARGET shellmuscle_app)
    shellmuscle_add_tests(controllers app shellmuscle_app shellmuscle_support PNG::PNG
                          nlohmann_json::nlohmann_json)
    target_compile_definitions(controllers_app_ShellmuscleCommandTest PRIVATE
                               SHELLMUSCLE_COMMAND="$<TARGET_FILE:shellmuscle_command>")
    add_dependencies(controllers_app_ShellmuscleCommandTest shellmuscle_command)
    # the reverse arthroplasty regenerates the seven default muscles on a cold cache (about 5
    # minutes on 2 shared cores) before its two short runs
    set(script ${CMAKE_CURRENT_BINARY_DIR}/controllers_app_ShellmuscleCommandTest_timeout.cmake)
    file(WRITE ${script}
         "foreach(t IN LISTS controllers_app_ShellmuscleCommandTest_TESTS)\n"
         "  if(t MATCHES \"ScenarioRsa\")\n"
         "    set_tests_properties(\${t} PROPERTIES TIMEOUT ${SHELLMUSCLE_DATA_TIMEOUT})\n"
         "  endif()\n"
         "endforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endif()
# The Python module's pytest suite (tests/python), on the module in build/python.
if(TARGET shellmuscle_python)
    add_test(NAME python.shellmuscle
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set(python_environment
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache")
    if(SHELLMUSCLE_SANITIZE)
        # The instrumented module loads into Debian's uninstrumented python3 only with the
        # sanitizer runtime first in the process. LeakSanitizer is off for this test: CPython,
        # NumPy and pytest's shell do not free their state at exit, and a suppression by module
        # would also hide a leak of ours reached from Python (the C++ tests check our code for
        # leaks); ASan's access checks and UBSan stay on.
        if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
            set(asan_runtime_name libclang_rt.asan-x86_64.so)
        else()
            set(asan_runtime_name libasan.so)
        endif()
        execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${asan_runtime_name}
                        OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
        list(APPEND python_environment "LD_PRELOAD=${asan_runtime}"
             "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:strict_string_checks=1")
    endif()
    set_tests_properties(python.shellmuscle PROPERTIES LABELS unit TIMEOUT ${SHELLMUSCLE_UNIT_TIMEOUT}
        ENVIRONMENT "${python_environment}"
        FIXTURES_REQUIRED default_muscle_cache)
endif()

add_subdirectory(verify)
add_subdirectory(fuzz)

add_test(NAME style.clang_format
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(style.clang_format PROPERTIES LABELS unit TIMEOUT ${SHELLMUSCLE_UNIT_TIMEOUT})
# each installs the build tree and configures and builds a small project against it
add_test(NAME install.consumer_project
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-consumer.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
add_test(NAME install.consumer_core
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-consumer.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer_core)
set_tests_properties(install.consumer_project install.consumer_core PROPERTIES
                     TIMEOUT 600 LABELS slow)

if(SHELLMUSCLE_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()

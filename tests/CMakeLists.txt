find_package(GTest REQUIRED)
include(GoogleTest)

# Paths the tests read: the repository's assets and the optional third-party data beside the checkout.
set(SHELLMUSCLE_TEST_DEFINES
    SHELLMUSCLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHELLMUSCLE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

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
        gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${folder}.${layer}."
                             DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
    endforeach()
endfunction()

# The core's tests link the core alone: they build and run without Simbody.
foreach(layer geometry material shell fields contact muscle generation io)
    shellmuscle_add_tests(shellmuscle ${layer} ShellMuscle::shellmuscle)
endforeach()
shellmuscle_add_tests(shellmuscle simbody ShellMuscle::simbody)
foreach(layer mesh distance model forces skeleton)
    shellmuscle_add_tests(bodies ${layer} ShellMuscle::opensim shellmuscle_support)
endforeach()
shellmuscle_add_tests(bodies opensim ShellMuscle::opensim shellmuscle_support)
foreach(layer actuators motion inverse forward)
    shellmuscle_add_tests(controllers ${layer} ShellMuscle::controllers shellmuscle_support)
endforeach()

add_subdirectory(verify)

add_test(NAME style.clang_format
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(style.clang_format PROPERTIES LABELS unit TIMEOUT 300)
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

find_package(GTest REQUIRED)
include(GoogleTest)

# Paths the tests read: the repository's assets and the optional third-party data beside the checkout.
set(SHELLMUSCLE_TEST_DEFINES
    SHELLMUSCLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHELLMUSCLE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

# One executable per test file, so a test file can be built and run on its own.
function(shellmuscle_add_tests folder)
    file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*Test.cpp)
    foreach(source ${test_sources})
        get_filename_component(test_name ${source} NAME_WE)
        set(target ${folder}_${test_name})
        add_executable(${target} ${source})
        target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
        target_compile_definitions(${target} PRIVATE ${SHELLMUSCLE_TEST_DEFINES})
        target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
        gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${folder}." DISCOVERY_TIMEOUT 60)
    endforeach()
endfunction()

shellmuscle_add_tests(shellmuscle ShellMuscle::shellmuscle)
shellmuscle_add_tests(bodies ShellMuscle::bodies)
shellmuscle_add_tests(controllers ShellMuscle::controllers)

add_test(NAME style.clang_format
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${PROJECT_SOURCE_DIR})
add_test(NAME install.consumer_project
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-consumer.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
set_tests_properties(install.consumer_project PROPERTIES TIMEOUT 600)

if(SHELLMUSCLE_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()

# arm_tracking: the inverse controller moving a planar two-joint arm with line muscles so that the
# hand follows a circle; see README.md.
add_executable(arm_tracking main.cpp)
target_link_libraries(arm_tracking PRIVATE ShellMuscle::controllers shellmuscle_support shellmuscle_example_cli)

if(SHELLMUSCLE_BUILD_TESTS)
    add_test(NAME example.arm_tracking
             COMMAND arm_tracking --out ${CMAKE_CURRENT_BINARY_DIR}/smoke_output --duration 0.2)
    set_tests_properties(example.arm_tracking PROPERTIES TIMEOUT ${SHELLMUSCLE_EXAMPLE_TIMEOUT} LABELS unit)
endif()

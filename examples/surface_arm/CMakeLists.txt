# surface_arm: a 1-DOF arm moved by four surface muscles (ShellMuscleSubsystem); see README.md.
add_executable(surface_arm main.cpp)
target_link_libraries(surface_arm PRIVATE ShellMuscle::bodies shellmuscle_support shellmuscle_example_cli)

if(SHELLMUSCLE_BUILD_TESTS)
    # Headless smoke run: 0.1 s on coarse muscles, output in the build folder.
    add_test(NAME example.surface_arm
             COMMAND surface_arm --out ${CMAKE_CURRENT_BINARY_DIR}/smoke_output --duration 0.1
                     --frame-interval 0.05 --elements-u 8 --elements-v 1)
    set_tests_properties(example.surface_arm PROPERTIES TIMEOUT ${SHELLMUSCLE_EXAMPLE_TIMEOUT} LABELS unit)
endif()

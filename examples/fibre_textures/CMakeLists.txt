# fibre_textures: an activated synthetic muscle shell, intact and locally paralysed; see README.md.
add_executable(fibre_textures main.cpp)
target_link_libraries(fibre_textures PRIVATE ShellMuscle::shellmuscle shellmuscle_example_cli)

if(SHELLMUSCLE_BUILD_TESTS)
    # Headless smoke run on a coarse mesh, output in the build folder.
    add_test(NAME example.fibre_textures
             COMMAND fibre_textures --out ${CMAKE_CURRENT_BINARY_DIR}/smoke_output
                     --elements-u 8 --elements-v 3 --steps 2 --grid-u 17 --grid-v 5)
    set_tests_properties(example.fibre_textures PROPERTIES TIMEOUT ${SHELLMUSCLE_EXAMPLE_TIMEOUT} LABELS unit)
endif()

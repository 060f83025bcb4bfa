# shellmuscle-generate-default-model: writes the embedded default shoulder model (assets/default_model).
add_executable(shellmuscle-generate-default-model main.cpp)
target_link_libraries(shellmuscle-generate-default-model PRIVATE shellmuscle_support shellmuscle_example_cli)
install(TARGETS shellmuscle-generate-default-model RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(SHELLMUSCLE_BUILD_TESTS)
    add_test(NAME example.generate_default_model
             COMMAND shellmuscle-generate-default-model ${CMAKE_CURRENT_BINARY_DIR}/smoke_default_model)
    set_tests_properties(example.generate_default_model PROPERTIES TIMEOUT ${SHELLMUSCLE_EXAMPLE_TIMEOUT} LABELS unit)
endif()

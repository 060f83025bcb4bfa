# Code shared by the tests, the verification program, the benchmarks and the examples whose subject
# it is (rigs, test models, the default-model generator): not public API, not installed. Header-only
# rigs are included as "support/<Name>.h"; the compiled ones are this library.
add_library(shellmuscle_support STATIC PlanarArmModel.cpp DefaultModelGenerator.cpp MuscleSweep.cpp)
target_include_directories(shellmuscle_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(shellmuscle_support PUBLIC ShellMuscle::controllers ShellMuscle::bodies)
